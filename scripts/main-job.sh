#!/usr/bin/env bash
# The main job on the built-in default: installs the dependencies, builds ShapeTF, then opens the
# PCA network (iv/networks/pca.iv) on the procedural CT-angiography phantom in shapetf-view when a
# display is there; without a display it renders that network offscreen to out/main-job.png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo > /dev/null
cmake --build build -j"$(nproc)"
mkdir -p out
if [ -n "${DISPLAY:-}" ] && [ -x build/viewers/shapetf-view ]; then
  exec build/viewers/shapetf-view "$@"
fi
if build/viewers/shapetf --help | grep -q "^  render"; then
  build/viewers/shapetf render --phantom --tf iv/tf/cta_01.iv -o out/main-job.png "$@"
  echo "main-job: no display; rendered the phantom with iv/tf/cta_01.iv to out/main-job.png"
else
  build/viewers/shapetf lut iv/tf/cta_01.iv --bits 8 > out/main-job.csv
  echo "main-job: wrote the LUT of iv/tf/cta_01.iv to out/main-job.csv"
fi
