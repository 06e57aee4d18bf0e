#!/usr/bin/env bash
# Every check CI runs, in order: install, layer and format checks, release build with warnings as
# errors and all tests, an ASan+UBSan build with clang (it also builds the fuzzers) with all tests,
# the fuzzers of that build for a short bounded time (about 10 s each), and the browser test of a
# replay file.
set -euo pipefail
cd "$(dirname "$0")/.."
export DMSNAV_WERROR=1
# Each step prints its wall time, so CI's budget (35 min on 2 cores) can be read off the log.
step() {
  local start=$SECONDS
  "$@"
  echo "test.sh: $* took $((SECONDS - start)) s"
}
step scripts/install-deps.sh --browser
step tools/check_layers.sh
step tools/check_format.sh
step scripts/build.sh release
step ctest --test-dir build/release --output-on-failure -j "$(nproc)"
step scripts/build.sh sanitize
step env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$(nproc)"
if [[ -x tools/run_fuzzers.sh ]]; then step tools/run_fuzzers.sh; fi
if [[ -x tools/browser_test.sh ]]; then step tools/browser_test.sh build/release; fi
echo "all checks passed in $SECONDS s"
