#!/usr/bin/env bash
# Installs every Debian package doorsim needs (idempotent, non-interactive), then configures and
# builds the Release tree in build/. Safe to run again: it installs only what is missing and
# rebuilds only what changed. (clang and its runtime libraries — libFuzzer, the sanitizers — are for
# scripts/fuzz; the build/ tree itself is g++.)
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build ccache pkg-config
  libmujoco-dev libosmesa6-dev libpcl-dev libopencv-dev liburdfdom-dev libeigen3-dev
  libgtest-dev libbenchmark-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libtbb-dev libsqlite3-dev libopenblas-dev liblapacke-dev
  chromium
  clang libclang-rt-14-dev valgrind
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}" >/dev/null
fi

cmake --preset default >/dev/null
cmake --build --preset default
