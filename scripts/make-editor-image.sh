#!/bin/sh
# Renders the transfer-function editor offscreen (EGL, no display needed):
#   docs/editor.png, docs/editor-zoom.png: the CT example of tests/image/EditorImageTest.cpp
#     (1200 x 760, and at 4x zoom);
#   docs/images/editor-{small,medium,large}.png: iv/tf/cta_01.iv with a switched-off trapezoid and
#     the read-out showing, at 640 x 320, 1200 x 600 and 1920 x 1080 (tests/editor/EditorImages.cpp);
#   docs/images/editor-2d.png: iv/tf/2d/cta_01_2d.iv in the 2D view over the head phantom's joint
#     histogram, 960 x 720 (tests/image/Editor2DImageTest.cpp).
# Run from the source root after a build in build/: scripts/make-editor-image.sh [build-dir]
set -eu
build=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
SHAPETF_EDITOR_IMAGE="$tmp/editor.ppm" "$build/tests/shapetf_image_tests" "the editor's colourbars show the description's colours"
convert "$tmp/editor.ppm" docs/editor.png
convert "$tmp/editor.ppm.zoom.ppm" docs/editor-zoom.png
SHAPETF_EDITOR_IMAGES=docs/images "$build/tests/shapetf_editor_tests" "editor screenshots for the documentation"
SHAPETF_EDITOR_2D_IMAGE="$tmp/editor-2d.png" "$build/tests/shapetf_image_tests" "the editor's 2D plane: histogram grey and footprint outlines where expected"
cp "$tmp/editor-2d.png" docs/images/editor-2d.png
echo "wrote docs/images/editor-2d.png"
echo "wrote docs/editor.png docs/editor-zoom.png docs/images/editor-small.png docs/images/editor-medium.png docs/images/editor-large.png"
