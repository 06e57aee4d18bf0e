#!/usr/bin/env bash
# The main job: install what is missing, build, and run the thesis evaluation on the built-in
# suites. Results land in results/thesis/ (report.md, summary.json, results.jsonl, replays).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh release
# Replays of the first 20 failed episodes (all of them: --replay failures; it reruns each one).
build/release/apps/dmsnav eval thesis --out results/thesis --replay 20 "$@"
echo "report: results/thesis/report.md"
