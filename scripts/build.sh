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
  # With clang the same build is the fuzz build (DMSNAV_FUZZ, docs/fuzzing.md): the libraries
  # carry libFuzzer's coverage too, the fuzz targets are built, and tools/run_fuzzers.sh uses them,
  # so CI compiles the sanitized code once.
  sanitize) args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG"
                  -DDMSNAV_SANITIZE=ON -DDMSNAV_BENCHMARKS=OFF)
            if command -v clang++ > /dev/null 2>&1; then
              args+=(-DCMAKE_CXX_COMPILER=clang++ -DDMSNAV_FUZZ=ON)
            else
              echo "build.sh: no clang++: the sanitize build uses the default compiler, without fuzzers" >&2
              args+=(-DDMSNAV_FUZZ=OFF)
            fi ;;
  *) echo "build.sh: unknown flavour '$flavour' (release, debug, sanitize)" >&2; exit 2 ;;
esac
# A build folder configured with another compiler (an older gcc sanitize build) starts afresh:
# CMake cannot switch the compiler of an existing cache.
cache="build/$flavour/CMakeCache.txt"
for a in "${args[@]}"; do
  if [[ "$a" == -DCMAKE_CXX_COMPILER=* && -f "$cache" ]]; then
    want=$(readlink -f "$(command -v "${a#-DCMAKE_CXX_COMPILER=}")")
    have=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$cache")
    have=$(readlink -f "$(command -v "$have" || echo "$have")")
    if [[ "$want" != "$have" ]]; then rm -rf "$cache" "build/$flavour/CMakeFiles"; fi
  fi
done
werror=OFF
[[ -n "${CI:-}" || -n "${DMSNAV_WERROR:-}" ]] && werror=ON
cmake -S . -B "build/$flavour" -G Ninja -DDMSNAV_WERROR=$werror "${args[@]}" > "build-$flavour.cmake.log" 2>&1 \
  || { cat "build-$flavour.cmake.log"; exit 1; }
cmake --build "build/$flavour" -j "$(nproc)"
