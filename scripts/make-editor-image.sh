#!/bin/sh
# Renders the transfer-function editor for the CT example of tests/image/EditorImageTest.cpp
# offscreen (EGL, no display needed) and writes docs/editor.png and docs/editor-zoom.png (4x zoom).
# Run from the source root after a build in build/: scripts/make-editor-image.sh [build-dir]
set -eu
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
SHAPETF_EDITOR_IMAGE="$tmp/editor.ppm" "$build/tests/shapetf_image_tests" "the editor's colourbars show the description's colours"
convert "$tmp/editor.ppm" docs/editor.png
convert "$tmp/editor.ppm.zoom.ppm" docs/editor-zoom.png
echo "wrote docs/editor.png docs/editor-zoom.png"
