#!/usr/bin/env bash
# Installs the Debian 12 packages of the peer benchmark (bench/peers/run_peers.py, docs/peers.md):
# VTK 9.1's Python bindings (vtkGPUVolumeRayCastMapper, vtkFixedPointVolumeRayCastMapper), numpy
# for the PSNR, and Xvfb, because Debian's VTK renders through GLX only. Not run by CI: the
# benchmark is not part of the test run (its smoke test skips the VTK part without these).
set -euo pipefail
packages=(python3 python3-numpy python3-vtk9 xvfb xauth)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-peers: all ${#packages[@]} packages are installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install-peers: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
/usr/bin/python3 -c "import vtk, numpy; print('install-peers: VTK', vtk.vtkVersion.GetVTKVersion(), 'numpy', numpy.__version__)"
