#!/usr/bin/env bash
# Installs VTK's Python module (Debian 12: python3-vtk9, about 40 packages), which only the
# optional test "interop: VTK builds the exported TF equal to the LUT" needs; without it that
# test is reported as skipped.
set -euo pipefail
if /usr/bin/python3 -c "import vtkmodules.vtkRenderingCore" 2>/dev/null; then
  echo "install-vtk-python: VTK's Python module is already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends python3-vtk9
