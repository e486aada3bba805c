#!/bin/sh
# Screenshots of shapetf-view for docs/app.md, taken under a virtual X server (xvfb-run).
# Usage: scripts/app-screenshots.sh [BUILD_DIR]   (default: build)
set -eu
build="${1:-build}"
app="$build/viewers/shapetf-view"
out="$(dirname "$0")/../docs/images"
mkdir -p "$out"
run() { xvfb-run -a -s "-screen 0 1600x1000x24" "$app" "$@"; }
run --tab pca --screenshot "$out/app-pca.png"
run --tab editor --screenshot "$out/app-editor.png"
run --tab pca-list --screenshot "$out/app-pca-list.png"
run "$(dirname "$0")/../iv/networks/basic.iv" --tab editor --screenshot "$out/app-basic.png"
run "$(dirname "$0")/../iv/networks/pca2d.iv" --tab pca --screenshot "$out/app-pca2d.png"
echo "wrote $out/app-pca.png $out/app-editor.png $out/app-pca-list.png $out/app-basic.png $out/app-pca2d.png"
