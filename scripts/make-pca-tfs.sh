#!/bin/sh
# Writes iv/tf/pca_A.iv .. pca_F.iv: the output TFs of the PCA model of the twelve CTA TFs
# (iv/tf/cta_01..12.iv, thesis 7.3) at the six equidistant slider positions A-F of Figure 7.4
# (s = 0, 0.2, ..., 1), using the built `shapetf` command. Then draws docs/pca-sliders.png.
#   usage: scripts/make-pca-tfs.sh [BUILD_DIR]   (default: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
shapetf="$build/viewers/shapetf"
[ -x "$shapetf" ] || { echo "make-pca-tfs.sh: $shapetf is not built" >&2; exit 2; }
model=$(mktemp --suffix=.iv)
trap 'rm -f "$model"' EXIT
"$shapetf" pca train "$root"/iv/tf/cta_*.iv --keep 0.95 -o "$model"
set -- A 0 B 0.2 C 0.4 D 0.6 E 0.8 F 1
while [ $# -gt 0 ]; do
  out="$root/iv/tf/pca_$1.iv"
  "$shapetf" pca apply "$model" --slider "$2" -o "$out"
  # Say where the file comes from, under the Inventor header line.
  sed -i "1a\\
\\
# Output of the PCA model of iv/tf/cta_01..12.iv (keep 0.95, one slider) at s = $2, position $1 of\\
# thesis Figure 7.4. Written by scripts/make-pca-tfs.sh; do not edit." "$out"
  shift 2
done
python3 "$root/scripts/plot-pca-sliders.py" "$root/docs/pca-sliders.png"
