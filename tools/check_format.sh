#!/usr/bin/env bash
# Fails when a C++ file differs from .clang-format (Google base, 100 columns).
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' 2>/dev/null || find . -name '*.[ch]pp' -not -path './build*')
if ((${#files[@]} == 0)); then echo "check_format: no files"; exit 0; fi
clang-format --dry-run -Werror "${files[@]}"
echo "check_format: ${#files[@]} files formatted"
