#!/usr/bin/env bash
# Installs exactly the Debian 12 packages vekta builds and tests with. Idempotent:
# packages already present are left alone, and apt-get update runs only when needed.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev          # Eigen 3.4: dense linear algebra
  libhdf5-dev            # HDF5 C library: results files
  libcli11-dev           # CLI11: command line
  libtomlplusplus-dev    # toml++: scene and protocol files
  libpng-dev             # libpng: image output
  libosmesa6-dev         # OSMesa: off-screen OpenGL
  libfftw3-dev           # FFTW3: diffraction patterns
  libboost-dev           # Boost.Math (headers only)
  libgtest-dev           # GoogleTest
  libbenchmark-dev       # Google Benchmark
  libfreetype-dev fonts-dejavu-core   # text labels in images
  libopenmpi-dev openmpi-bin          # distributed sweeps
  nlohmann-json3-dev     # JSON summaries
  gnuplot-nox            # vekta plot (pngcairo terminal)
  python3-h5py           # checks that results files are readable with h5py
  python3-meshio         # tests read the XDMF of run files as ParaView would
  clang-format           # the formatting check of CI (scripts/check_format.sh)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
