#!/bin/sh
# Re-makes tests/reference/network-*.png from this build (after a deliberate change of how the
# editor or the slicer draws): runs the network image tests, which write each network's image to
# the build tree, and copies those over the references. Look at the new images before committing.
# Usage: scripts/update-network-references.sh [BUILD_DIR]   (default: build)
set -eu
build="${1:-build}"
src="$(cd "$(dirname "$0")/.." && pwd)"
"$build/tests/shapetf_networks_tests" "*renders like its reference*" > /dev/null 2>&1 || true
for name in basic advanced pca tf2d pca2d; do
  image="$(ls -t "$build"/test-tmp/network-"$name"-*/network-"$name".png | head -n 1)"
  cp "$image" "$src/tests/reference/network-$name.png"
  echo "updated tests/reference/network-$name.png from $image"
done
