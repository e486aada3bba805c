#!/usr/bin/env bash
# Regenerates iv/presets/: 3D Slicer's CT and MR volume-rendering presets imported as TF files
# (shapetf import, docs/interop.md), and docs/interop-presets-table.md, the import report.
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
"$shapetf" import slicer "$xml" --all -o "$tmp/all" > "$tmp/report.md"
rm -rf "$root/iv/presets"
mkdir -p "$root/iv/presets"
for f in "$tmp"/all/CT-*.iv "$tmp"/all/MR-*.iv; do
  # The header names the source file only, so the files do not depend on where it lay.
  cp "$f" "$root/iv/presets/"
done
{
  echo "<!-- written by scripts/make-presets.sh from Slicer's presets.xml; do not edit -->"
  cat "$tmp/report.md"
} > "$root/docs/interop-presets-table.md"
echo "make-presets: $(ls "$root/iv/presets" | wc -l) presets in iv/presets"
