#!/usr/bin/env bash
# Builds the libFuzzer targets of bt/ with clang (ASan + UBSan) in build/fuzz and runs each for
# a bounded time over the seed corpus (bt/fuzz/corpus/) and, when present, BT.CPP's corpus in
# ../shared. Exits non-zero on a crash, leak, sanitizer report or timeout.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-20}"
jobs="${FUZZ_BUILD_JOBS:-2}"

cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DDMSNAV_FUZZ=ON -DBUILD_TESTING=OFF -DDMSNAV_BENCHMARKS=OFF \
  > build/fuzz.configure.log
cmake --build build/fuzz --target bt_xml_loader_fuzz bt_script_fuzz -j "$jobs"

run() {  # name, seed corpus directories...
  local name="$1"; shift
  local work="build/fuzz/corpus_${name}"
  mkdir -p "$work"
  local dirs=("$work")
  for d in "$@"; do [[ -d "$d" ]] && dirs+=("$d"); done
  echo "fuzz: $name for ${seconds}s over ${dirs[*]}"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "build/fuzz/bt/bt_${name}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=8192 -artifact_prefix="build/fuzz/${name}_" "${dirs[@]}"
}

run xml_loader bt/fuzz/corpus/xml ../shared/external/btcpp/fuzzing/corpus/bt_corpus \
  ../shared/external/nav2/jazzy/behavior_trees
run script bt/fuzz/corpus/script
echo "fuzz: no crash, leak or timeout"
