#!/usr/bin/env bash
# Installs capillary's build and test dependencies from Debian 12's packages.
# Idempotent and fast when everything is present: apt is only called for missing packages.
set -euo pipefail
packages=(
  build-essential cmake pkg-config
  catch2 libbenchmark-dev libeigen3-dev libboost-dev libgsl-dev libxxhash-dev
  libcli11-dev libfmt-dev nlohmann-json3-dev
  python3 python3-matplotlib python3-numpy python3-scipy
  liggghts libliggghts-dev libopenmpi-dev
  python3-dev pybind11-dev python3-pybind11 python3-pytest
  clang libclang-rt-dev libomp-dev
)
# Optional extras, requested by name: ./scripts/install-deps.sh lammps
packages+=("$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "capillary: installing ${missing[*]}" >&2
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
