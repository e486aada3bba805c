#!/usr/bin/env bash
# The main job on the built-in default: installs the dependencies, builds ShapeTF, then opens the
# PCA network (iv/networks/pca.iv) on the procedural CT-angiography phantom in shapetf-view when a
# display is there; without one it runs the same window under xvfb-run and saves a screenshot to
# out/main-job.png. Extra arguments go to shapetf-view (e.g. --volume FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
if [ -n "${DISPLAY:-}" ]; then
  exec build/viewers/shapetf-view "$@"
fi
# No display: the same application on a virtual X server, saved as a screenshot.
xvfb-run -a -s "-screen 0 1600x1000x24" build/viewers/shapetf-view --screenshot out/main-job.png "$@"
echo "main-job: no display; shapetf-view opened iv/networks/pca.iv on the built-in phantom, screenshot in out/main-job.png"
