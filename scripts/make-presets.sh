#!/usr/bin/env bash
# Regenerates iv/presets/: 3D Slicer's CT and MR volume-rendering presets imported as TF files
# (shapetf import, docs/interop.md), and the import report's table in docs/interop.md.
# usage: scripts/make-presets.sh [BUILD_DIR] [PRESETS_XML]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
xml="${2:-$root/../shared/data/presets/slicer-presets.xml}"
shapetf="$build/viewers/shapetf"
[ -x "$shapetf" ] || { echo "make-presets: no $shapetf (build the shapetf target first)" >&2; exit 2; }
[ -f "$xml" ] || { echo "make-presets: no presets file $xml" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# Tissue names where the preset's name says one tissue (curated here, not guessed from words:
# CT-Soft-Tissue stays unnamed because the vocabulary's "soft tissue" means brain, and presets
# that show several tissues, such as CT-AAA or CT-Cardiac, stay unnamed).
tissues=(
  CT-Bone=bone CT-Bones=bone CT-Cropped-Volume-Bone=bone
  CT-Chest-Vessels=vessels CT-Coronary-Arteries=vessels CT-Coronary-Arteries-2=vessels
  CT-Coronary-Arteries-3=vessels CT-Pulmonary-Arteries=vessels CT-Liver-Vasculature=vessels
  MR-Angio=vessels CT-Fat=fat CT-Lung=lung CT-Muscle=muscle MR-T2-Brain=brain
)
tissue_args=()
for t in "${tissues[@]}"; do tissue_args+=(--tissue "$t"); done
"$shapetf" import slicer "$xml" --all -o "$tmp/all" "${tissue_args[@]}" > "$tmp/report.md"
rm -f "$root"/iv/presets/*.iv   # README.md and the licence stay
mkdir -p "$root/iv/presets"
# The files' header names the source file only, so they do not depend on where it lay.
cp "$tmp"/all/CT-*.iv "$tmp"/all/MR-*.iv "$root/iv/presets/"
# The import report (all presets of the file) replaces the table between the markers.
python3 - "$root/docs/interop.md" "$tmp/report.md" <<'PY'
import sys
doc, table = sys.argv[1], open(sys.argv[2]).read()
text = open(doc).read()
begin, end = "<!-- presets-table-begin -->", "<!-- presets-table-end -->"
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(doc, "w").write(head + begin + "\n" + table + end + tail)
PY
echo "make-presets: $(ls "$root"/iv/presets/*.iv | wc -l) presets in iv/presets"
