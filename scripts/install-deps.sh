#!/usr/bin/env bash
# Installs every Debian 12 package that building, testing and running ShapeTF needs.
# Coin dlopen()s libsimage.so, libGLU.so, libz.so, libfreetype.so and libfontconfig.so by their
# unversioned names, which only the -dev packages provide, so those are named here too.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git ccache
  libcoin-dev libsoqt520-dev libeigen3-dev catch2
  libsimage-dev libglu1-mesa-dev zlib1g-dev libfreetype-dev libfontconfig-dev
  libgdcm-dev libnifti-dev
  libegl-dev libegl-mesa0 libgl1-mesa-dri libgl-dev
  xvfb xauth x11-utils
  python3 python3-pivy python3-numpy
  imagemagick
  clang libclang-rt-14-dev llvm
  libtinyxml2-dev nlohmann-json3-dev
  doxygen
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages are installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
