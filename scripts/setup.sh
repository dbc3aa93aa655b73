#!/usr/bin/env bash
# Installs the Debian packages the project needs (only those missing), then configures and
# builds it in build/ (Release). Usage: scripts/setup.sh [extra cmake options...]
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make pkg-config libmujoco-dev libeigen3-dev libosmesa6-dev libyaml-cpp-dev
          libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libglpk-dev zlib1g-dev ffmpeg
          libqhull-dev   # MuJoCo's CMake config names the qhull headers
          nlohmann-json3-dev   # the tests read summary.json with it, tss sweep too
          parallel)            # GNU parallel: the tests run a sweep plan with it
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

build_dir=${TSS_BUILD_DIR:-build}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build_dir" -j"$(nproc)"
