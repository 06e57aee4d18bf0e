#!/usr/bin/env bash
# Configures and builds one flavour into build/<flavour>: release (default), debug or sanitize.
set -euo pipefail
cd "$(dirname "$0")/.."
flavour=${1:-release}
case "$flavour" in
  release)  args=(-DCMAKE_BUILD_TYPE=Release) ;;
  debug)    args=(-DCMAKE_BUILD_TYPE=Debug) ;;
  # -O1 -g1 (line tables): ASan's usual setting; it builds in about half the time of -O2 -g and
  # keeps file:line in every report.
  sanitize) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
                  -DDMSNAV_SANITIZE=ON -DDMSNAV_BENCHMARKS=OFF) ;;
  *) echo "build.sh: unknown flavour '$flavour' (release, debug, sanitize)" >&2; exit 2 ;;
esac
werror=OFF
[[ -n "${CI:-}" || -n "${DMSNAV_WERROR:-}" ]] && werror=ON
cmake -S . -B "build/$flavour" -G Ninja -DDMSNAV_WERROR=$werror "${args[@]}" > "build-$flavour.cmake.log" 2>&1 \
  || { cat "build-$flavour.cmake.log"; exit 1; }
cmake --build "build/$flavour" -j "$(nproc)"
