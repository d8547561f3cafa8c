#!/usr/bin/env bash
# Installs rheochaos' build and test dependencies from Debian 12 packages.
# Idempotent: packages already present are not touched, and apt is not called at all
# when nothing is missing.
set -euo pipefail
setup_started=$(date +%s)

packages=(
  build-essential cmake pkg-config git
  libsundials-dev libeigen3-dev libfftw3-dev libgsl-dev libhdf5-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev pybind11-dev liblapack-dev
  python3 python3-dev python3-numpy python3-matplotlib python3-pil python3-h5py python3-scipy python3-pytest
  python3-nbformat python3-nbclient python3-nbconvert python3-ipykernel
  lammps
  libopenmpi-dev openmpi-bin
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages already installed ($(( $(date +%s) - setup_started )) s)"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "== stage setup done in $(( $(date +%s) - setup_started )) s"
