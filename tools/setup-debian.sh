#!/usr/bin/env bash
# Installs the Debian 12 packages hydem needs, only those that are missing.
set -euo pipefail
packages=(cmake g++ make ninja-build pkg-config libeigen3-dev libtbb-dev libhdf5-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev
  snakemake python3-pandas python3-matplotlib python3-h5py python3-numpy python3-scipy
  python3-pytest python3-yaml)  # python3-yaml comes with snakemake; named for the bench test and deck
missing=()
for p in "${packages[@]}"; do
  # Installed, not merely known: `dpkg -s` also succeeds for a removed package whose
  # configuration files are left ("deinstall ok config-files").
  [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
