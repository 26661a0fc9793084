#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Installs UrbanLens' build and test dependencies from Debian 12's packages.
# Idempotent: does nothing when everything is already installed.
set -euo pipefail
packages=(
  cmake ninja-build g++ pkg-config ccache
  libvtk9-dev libvtk9-qt-dev qtbase5-dev libqt5opengl5-dev
  libcitygml-dev libcgal-dev libgeographiclib-dev libopenexr-dev libexpat1-dev libjsoncpp-dev libx11-dev libboost-dev
  libproj-dev proj-data zlib1g-dev
  libgtest-dev libbenchmark-dev libpng-dev libjpeg-dev libutfcpp-dev libgl1-mesa-dev libcli11-dev libtinygltf-dev
  clang-14 libclang-rt-14-dev clang-format-14
  xvfb xauth mesa-utils libgl1-mesa-dri
  python3-vtk9 python3-dev python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
