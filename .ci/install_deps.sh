#!/usr/bin/env bash
# Installs navbox's build and test dependencies from Debian 12 apt, only when
# one of them is missing. Safe to run any number of times.
set -euo pipefail

packages=(
  cmake
  g++
  ninja-build
  libeigen3-dev
  libgtest-dev
  libgmock-dev
  libbenchmark-dev
  cyclonedds-dev
  cyclonedds-tools
  rt-tests
  nlohmann-json3-dev
  libcli11-dev
  libtomlplusplus-dev
  python3
  python3-matplotlib
  binutils
  libopencv-dev
  libyaml-cpp-dev
  libtinyobjloader-dev
  libegl-dev
  libopengl-dev
  libgl-dev
  libegl-mesa0
  libgl1-mesa-dri
  g++-aarch64-linux-gnu
  g++-arm-linux-gnueabihf
  qemu-user
)

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "${package}" 2>/dev/null || true)"
  if [[ "${status}" != "install ok installed" ]]; then
    missing+=("${package}")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install_deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
as_root=()
if [[ "$(id -u)" -ne 0 ]]; then
  as_root=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
