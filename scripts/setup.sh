#!/usr/bin/env bash
# Installs every Debian package asbal needs to build, test, plot and validate.
# Idempotent: packages already present are not fetched again; apt-get update runs at most once.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libcli11-dev libfmt-dev libeigen3-dev nlohmann-json3-dev libnlopt-cxx-dev libnlopt-dev
  libsuitesparse-dev libopenblas-dev libcairo2-dev libgtest-dev libgmock-dev libbenchmark-dev libomp-dev clang libclang-rt-14-dev
  python3-vtk9
  python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pandas python3-distributed
  python3-matplotlib python3-pytest jupyter-nbconvert python3-ipykernel python3-nbformat python3-nbclient
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
