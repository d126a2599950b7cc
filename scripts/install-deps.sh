#!/usr/bin/env bash
# Installs (as root, from Debian 12's packages) whatever SurfelKit needs and is missing.
set -euo pipefail
packages=(
  build-essential cmake git
  paraview paraview-dev python3-paraview
  libeigen3-dev libfftw3-dev libnanoflann-dev libgtest-dev googletest
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools libqt5xmlpatterns5-dev
  libhdf5-dev libutfcpp-dev libdouble-conversion-dev zlib1g-dev libtiff-dev
  libtheora-dev python3-dev libpng-dev libgl-dev libnetcdf-dev libopenmpi-dev
  python3-mpi4py libxml2-dev liblzma-dev liblz4-dev libjpeg-dev libglew-dev
  libgl2ps-dev libgdal-dev libfreetype-dev libavcodec-dev libavformat-dev
  libavutil-dev libswscale-dev libexpat1-dev libboost-dev libx11-dev libxt-dev
  libjsoncpp-dev libpugixml-dev libprotobuf-dev libcgns-dev libexodusii-dev
  python3-numpy xvfb xauth libgl1-mesa-dri
  # CGAL (header-only, GPL): ground truth for the real-mesh geodesic benchmark only,
  # never linked into the plugin; without it that one program is skipped.
  libcgal-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages (${missing[*]}); run as root to install them" >&2
  exit 1
fi
echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y -q --no-install-recommends "${missing[@]}"
