#!/usr/bin/env bash
# Install the Debian packages IceBond needs to build, test, plot and run the paper workflow (only those missing).
set -euo pipefail
packages=(g++ cmake make pkg-config libbullet-dev libeigen3-dev libboost-program-options-dev
          libgtest-dev libgmock-dev libbenchmark-dev libomp-dev python3-numpy python3-matplotlib
          python3-scipy snakemake ffmpeg pybind11-dev python3-pybind11 python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "[deps] installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
