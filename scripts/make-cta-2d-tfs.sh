#!/bin/sh
# Re-makes the 2D expert set iv/tf/2d/cta_01_2d.iv .. cta_12_2d.iv from the twelve 1D CTA TFs of
# thesis Table 7.2 (iv/tf/cta_01..12.iv): `shapetf pca expert-2d` gives each vessel trapezoid the
# gradient band measured on the 256^3 CTA head phantom (docs/tf2d.md, "The 2D expert set"; each
# file's header says what was measured and chosen). Deterministic: a rerun writes the same files.
# Usage: scripts/make-cta-2d-tfs.sh [BUILD_DIR]   (default: build)
set -eu
build="${1:-build}"
src="$(cd "$(dirname "$0")/.." && pwd)"
cd "$src"
"$build/viewers/shapetf" pca expert-2d iv/tf/cta_01.iv iv/tf/cta_02.iv iv/tf/cta_03.iv iv/tf/cta_04.iv \
  iv/tf/cta_05.iv iv/tf/cta_06.iv iv/tf/cta_07.iv iv/tf/cta_08.iv iv/tf/cta_09.iv iv/tf/cta_10.iv \
  iv/tf/cta_11.iv iv/tf/cta_12.iv -d iv/tf/2d
