#!/usr/bin/env bash
# Installs the Debian 12 packages ladderflow needs (as root) and builds it in
# build/ with the standard CMake commands. Safe to run again: apt and CMake
# skip what is already done.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  cmake ninja-build g++ pkg-config
  libpcl-dev libeigen3-dev libboost-dev libboost-filesystem-dev
  libyaml-cpp-dev nlohmann-json3-dev libcairo2-dev
  libgtest-dev libbenchmark-dev hyperfine
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs=$(nproc)
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
