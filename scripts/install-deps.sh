#!/usr/bin/env bash
# Installs the Debian 12 packages dmsnav needs, only those that are missing (idempotent).
# Usage: scripts/install-deps.sh [--browser]   (--browser adds Chromium and Node for replay tests)
set -euo pipefail

packages=(cmake ninja-build g++ clang libclang-rt-14-dev libgtest-dev libgmock-dev
          libbenchmark-dev libeigen3-dev libyaml-cpp-dev libtinyxml2-dev libcli11-dev nlohmann-json3-dev libpng-dev
          pkg-config clang-format)
if [[ "${1:-}" == "--browser" ]]; then
  packages+=(chromium)
  # Node may come from elsewhere (a nodesource build bundles npm and conflicts with Debian's npm
  # package): take Debian's only for what is not already on the PATH.
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -ne 0 ]] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present"
fi
