#!/usr/bin/env bash
# Installs the Debian 12 packages isph needs to build, test and run. Idempotent: when every
# package is present it returns in well under a second without touching the network.
set -euo pipefail
# Zoltan's CMake package names the .so links of PT-Scotch, Scotch and zlib: their -dev packages.
# gnuplot draws the plots (run as a program); FreeType and DejaVu the text in the frames;
# OpenVDB the 3D surfaces of water and soil (its CMake module needs Boost.Iostreams).
# Debian's Python with pandas, numpy and h5py: the tests read every CSV and frame as users do.
packages=(
  build-essential cmake pkg-config
  libcgal-dev libeigen3-dev libsuitesparse-dev libassimp-dev libosmesa6-dev
  libhdf5-openmpi-dev hdf5-tools libgtest-dev libyaml-cpp-dev libcli11-dev
  libspdlog-dev libfmt-dev libpng-dev ffmpeg libhypre-dev mpi-default-dev mpi-default-bin
  libtrilinos-zoltan-dev libptscotch-dev libscotch-dev zlib1g-dev
  gnuplot-nox fonts-dejavu-core libfreetype-dev libopenvdb-dev libboost-iostreams-dev
  python3-pandas python3-numpy python3-h5py
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root or install them with apt-get" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
apt-get update -qq
DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
