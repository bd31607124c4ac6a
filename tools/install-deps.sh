#!/usr/bin/env bash
# Installs what b747sim needs from Debian 12 packages; idempotent, and fast when all is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libsundials-dev libyaml-cpp-dev libhdf5-dev hdf5-tools libcli11-dev
  googletest libgtest-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib
  parallel
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
