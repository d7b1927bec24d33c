#!/usr/bin/env bash
# Installs the Debian packages evodyn builds and runs with (needs root or sudo).
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  libmujoco-dev libqhull-dev libeigen3-dev libosmesa6-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libpng-dev gnuplot-nox ffmpeg jq
  openmpi-bin libopenmpi-dev
  pybind11-dev python3-pybind11 python3-numpy python3-pandas python3-pytest python3-pil
  python3-matplotlib jupyter-nbconvert python3-ipykernel python3-nbclient
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq
  $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
