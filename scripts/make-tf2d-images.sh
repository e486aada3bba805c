#!/usr/bin/env bash
# Regenerates docs/images/tf2d-side-by-side.png (docs/tf2d-rendering.md): the phantom with the best
# 1D vessel trapezoid (left) and the best 2D primitive (right) at 80 % vessel coverage, found and
# rendered by bench_tf2d_purity (offscreen, no display needed); prints the purity table as well.
# Usage: scripts/make-tf2d-images.sh [BUILD_DIR] [PHANTOM_SIZE]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
size="${2:-256}"
bench="$build/bench/bench_tf2d_purity"
[ -x "$bench" ] || { echo "make-tf2d-images: $bench not built" >&2; exit 1; }
mkdir -p docs/images
"$bench" --size "$size" --image docs/images/tf2d-side-by-side.png
