#!/usr/bin/env bash
# Regenerates docs/images/tf2d-network.png (docs/tf2d-rendering.md, "End to end"): the network
# iv/networks/tf2d.iv (256^3 phantom, cta_01_2d, slicer POST) rendered offscreen by `shapetf
# render --network` at the network's own camera. Look at the image before committing it.
# Usage: scripts/make-tf2d-network-image.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
cli="$build/viewers/shapetf"
[ -x "$cli" ] || { echo "make-tf2d-network-image: $cli not built" >&2; exit 1; }
mkdir -p docs/images
"$cli" render --network iv/networks/tf2d.iv --size 480x320 -o docs/images/tf2d-network.png
echo "wrote docs/images/tf2d-network.png"
