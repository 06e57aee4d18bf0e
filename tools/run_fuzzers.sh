#!/usr/bin/env bash
# Runs every libFuzzer target (docs/fuzzing.md) for a bounded time over its seed corpus: the
# folder <layer>/fuzz/corpus/<target>/ and the repository's and ../shared/external's real files,
# read in place. Exits non-zero when any target reports a crash, leak, sanitizer report, timeout
# or out-of-memory; the reproducer is kept as <build>/fuzz-artifacts/<target>-crash-...
#
# The fuzzers are those of the sanitize build (scripts/build.sh sanitize: clang, ASan+UBSan,
# DMSNAV_FUZZ) when it exists; run alone, the script configures and builds its own in build/fuzz.
#
#   FUZZ_SECONDS=600 tools/run_fuzzers.sh            every target for 10 minutes
#   tools/run_fuzzers.sh map suite                   only these targets
#   FUZZ_BUILD_DIR=build/h-fuzz tools/run_fuzzers.sh a given build (FUZZ_BUILD=0: as it is)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${FUZZ_SECONDS:-10}"
# Per input, wall clock: raise it on a machine shared with other work, where a niced fuzzer can
# wait seconds for a core (a "timeout" is then the load, not the input: rerun the artifact alone).
timeout="${FUZZ_TIMEOUT:-10}"
jobs="${FUZZ_BUILD_JOBS:-2}"
shared=../shared/external

has_fuzzers() { grep -qs '^DMSNAV_FUZZ:BOOL=ON' "$1/CMakeCache.txt"; }

build="${FUZZ_BUILD_DIR:-}"
if [[ -z "$build" ]]; then
  if has_fuzzers build/sanitize; then
    build=build/sanitize
  else
    build=build/fuzz
    mkdir -p "$build"
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" -DCMAKE_CXX_COMPILER=clang++ \
      -DDMSNAV_FUZZ=ON -DBUILD_TESTING=OFF -DDMSNAV_BENCHMARKS=OFF > "$build/configure.log" 2>&1 \
      || { cat "$build/configure.log"; exit 1; }
  fi
fi
has_fuzzers "$build" || { echo "run_fuzzers: $build is not a DMSNAV_FUZZ build" >&2; exit 2; }
# FUZZ_BUILD=0: run what is built (e.g. several runs of this script at once on one build).
if [[ "${FUZZ_BUILD:-1}" != 0 ]]; then cmake --build "$build" --target fuzzers -j "$jobs"; fi

# name, binary (in the build), max input length, seed folders... [-- seed files...]
targets=(
  "xml_loader bt/bt_xml_loader_fuzz 8192 bt/fuzz/corpus/xml $shared/btcpp/fuzzing/corpus/bt_corpus
     $shared/nav2/jazzy/behavior_trees trees"
  "script bt/bt_script_fuzz 4096 bt/fuzz/corpus/script"
  "btlog bt/bt_btlog_fuzz 4096 bt/fuzz/corpus/btlog"
  "map core/core_map_fuzz 65536 core/fuzz/corpus/map worlds $shared/maps
     -- eval/test/data/room.yaml eval/test/data/room.pgm"
  "trajectory sim/sim_trajectory_fuzz 16384 sim/fuzz/corpus/trajectory $shared/pedestrians
     -- eval/test/data/trajectory_ok.txt eval/test/data/trajectory_malformed.txt"
  "nav_params nav/nav_params_fuzz 16384 nav/fuzz/corpus/nav_params params
     $shared/nav2/humble/params $shared/turtlebot3 -- eval/test/data/room_nav.yaml"
  "scenario eval/eval_scenario_fuzz 8192 eval/fuzz/corpus/scenario scenarios
     -- eval/test/data/room_scenario.yaml eval/test/data/suite/peds.yaml
        eval/test/data/suite/drive.yaml"
  "suite eval/eval_suite_fuzz 4096 eval/fuzz/corpus/suite suites eval/test/data/suite"
)

selected=("$@")
failed=()
mkdir -p "$build/fuzz-artifacts"
for entry in "${targets[@]}"; do
  read -r -a words <<< "$(echo $entry)"
  name=${words[0]} binary="$build/${words[1]}" max_len=${words[2]}
  if ((${#selected[@]})) && [[ ! " ${selected[*]} " =~ " $name " ]]; then continue; fi
  work="$build/fuzz-corpus/$name"  # new inputs go here, so later runs start from them
  mkdir -p "$work"
  dirs=("$work") files=() in_files=0
  for w in "${words[@]:3}"; do
    if [[ "$w" == "--" ]]; then in_files=1; continue; fi
    if ((in_files)); then [[ -f "$w" ]] && files+=("$w"); else [[ -d "$w" ]] && dirs+=("$w"); fi
  done
  seed_files=()
  if ((${#files[@]})); then seed_files=("-seed_inputs=$(IFS=,; echo "${files[*]}")"); fi
  echo "fuzz: $name for ${seconds}s over ${dirs[*]} ${files[*]}"
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      "$binary" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 -max_len="$max_len" \
      -print_final_stats=1 -artifact_prefix="$build/fuzz-artifacts/$name-" "${seed_files[@]}" \
      "${dirs[@]}" > "$build/fuzz-$name.log" 2>&1; then
    tail -n 60 "$build/fuzz-$name.log"
    failed+=("$name")
  fi
  grep -E '^#[0-9]+[[:space:]]+DONE|^stat::number_of_executed_units|^stat::average_exec_per_sec' \
    "$build/fuzz-$name.log" | sed "s/^/fuzz: $name: /" || true
done

if ((${#failed[@]})); then
  echo "fuzz: FAILED: ${failed[*]} (logs: $build/fuzz-<name>.log, inputs: $build/fuzz-artifacts/)"
  exit 1
fi
echo "fuzz: no crash, leak or timeout"
