#!/usr/bin/env bash
# Installs what b747sim needs from Debian 12 packages; idempotent, and fast when all is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git pkg-config
  libeigen3-dev libsundials-dev libyaml-cpp-dev libhdf5-dev zlib1g-dev hdf5-tools libcli11-dev
  googletest libgtest-dev libbenchmark-dev
  python3 python3-h5py python3-numpy python3-matplotlib
  parallel
)
# the cluster test needs a real single-node Slurm; installed as tested, recommends included
cluster_packages=(slurm-wlm munge)

missing_of() {
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${packages[@]}")
mapfile -t missing_cluster < <(missing_of "${cluster_packages[@]}")
if [ ${#missing[@]} -eq 0 ] && [ ${#missing_cluster[@]} -eq 0 ]; then
  echo "install-deps: all $(( ${#packages[@]} + ${#cluster_packages[@]} )) packages present"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "install-deps: installing ${missing[*]} ${missing_cluster[*]}"
$sudo apt-get update -qq
if [ ${#missing[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
if [ ${#missing_cluster[@]} -gt 0 ]; then
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing_cluster[@]}"
fi
