#!/usr/bin/env bash
# Every check CI runs, in order: install, layer and format checks, release build with warnings as
# errors and all tests, an ASan+UBSan build with all tests, the fuzzers for a short bounded time,
# and the browser test of a replay file.
set -euo pipefail
cd "$(dirname "$0")/.."
export DMSNAV_WERROR=1
scripts/install-deps.sh --browser
tools/check_layers.sh
tools/check_format.sh
scripts/build.sh release
ctest --test-dir build/release --output-on-failure -j "$(nproc)"
scripts/build.sh sanitize
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir build/sanitize --output-on-failure -j "$(nproc)"
if [[ -x tools/run_fuzzers.sh ]]; then tools/run_fuzzers.sh; fi
if [[ -x tools/browser_test.sh ]]; then tools/browser_test.sh build/release; fi
echo "all checks passed"
