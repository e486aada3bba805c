#!/usr/bin/env bash
# Regenerates the images of docs/rendering.md with `shapetf render` (offscreen, no display needed).
# Usage: scripts/make-render-images.sh [BUILD_DIR] [DATA_DIR]
# Images of real data are skipped when the data folder lacks the file.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
data="${2:-../shared/data}"
cli="$build/viewers/shapetf"
out=docs/images
mkdir -p "$out"
[ -x "$cli" ] || { echo "make-render-images: $cli not built" >&2; exit 1; }

# The phantom through the example network (vessels, faint skull, shading).
"$cli" render --network iv/networks/phantom_slicer.iv --size 384x384 --view 180,60 -o "$out/render-phantom-network.png"
# The phantom (open at the top, seen from above and behind) with the thesis CTA_1; MIP of the network's TF and AIP of
# CTA_1 from the same view.
# 400 slices: more than one per voxel, against the wood-grain pattern of a hard bone surface.
"$cli" render --phantom --size 256x256 --view 180,60 --slices 400 -o "$out/render-phantom-cta01.png"
"$cli" render --network iv/networks/phantom_slicer.iv --size 256x256 --view 180,60 --mode mip -o "$out/render-phantom-mip.png"
"$cli" render --phantom --size 256x256 --view 180,60 --mode aip -o "$out/render-phantom-aip.png"
# 2D multi-texture path of the same network, no shading (the 2D path has none).
"$cli" render --network iv/networks/phantom_slicer.iv --size 256x256 --view 180,60 --texture 2d -o "$out/render-phantom-2d.png"

# The PCA slider on the CTA phantom, seen from above into the open skull (the default view of
# `shapetf render --phantom`): the TF at slider 0, 0.5 and 1 of the model of the twelve CTA TFs.
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
"$cli" pca train iv/tf/cta_*.iv -o "$tmp/model.iv" > /dev/null
for s in 0 0.5 1; do
  "$cli" pca apply "$tmp/model.iv" --slider "$s" -o "$tmp/slider-$s.iv" > /dev/null
  "$cli" render --phantom --phantom-size 256 --phantom-psf 2 --tf "$tmp/slider-$s.iv" --size 384x384 --slices 768 -o "$out/phantom-slider-$s.png"
done
if command -v montage > /dev/null; then
  montage "$out/phantom-slider-0.png" "$out/phantom-slider-0.5.png" "$out/phantom-slider-1.png" -tile 3x1 \
    -geometry +2+0 -background black "$out/phantom-sliders.png"
fi
# Voxel-grid rings (docs/rendering.md, "Voxel-grid rings"): the phantom with the thesis CTA_1 from
# above, trilinear against cubic B-spline reconstruction, on both renderers (CPU ray caster here).
for r in slices raycast; do
  name="$([ "$r" = slices ] && echo slicer || echo raycast)"
  for i in linear cubic; do
    "$cli" render --phantom --size 384x384 --view 180,60 --renderer "$r" --interpolation "$i" \
      -o "$out/rings-$name-$i.png"
  done
done
"$cli" render --phantom --size 768x768 --view 180,60 --interpolation cubic -o "$out/rings-render-phantom-cubic.png"
# The ray caster with jitter TRUE (a per-pixel offset of the first sample), which `shapetf render`
# has no option for: a network around iv/tf/cta_01.iv's description.
for i in LINEAR CUBIC; do
  { echo '#Inventor V2.1 ascii'
    echo 'Separator {'
    echo '  SoLoadRaw { }'
    echo '  DEF TF'
    grep -v '^#' iv/tf/cta_01.iv
    echo '  SoLut {'
    echo '    arrayColor = DEF LUT1D SoLUT1D { params USE TF bitsUsed = USE TF.bitsUsed } . arrayColor'
    echo '    arrayAlpha = USE LUT1D.arrayAlpha bitsUsed = USE TF.bitsUsed dataRange = USE TF.dataRange'
    echo '  }'
    echo "  SoVolumeRaycaster { jitter TRUE interpolation $i backend CPU }"
    echo '}'; } > "$tmp/rings-jitter.iv"
  lower="$(echo "$i" | tr 'A-Z' 'a-z')"
  "$cli" render --network "$tmp/rings-jitter.iv" --size 768x768 --view 180,60 -o "$out/rings-raycast-$lower-jitter.png"
done
# The main job's window (shapetf-view on iv/networks/pca.iv) under a virtual X server.
if command -v xvfb-run > /dev/null && [ -x "$build/viewers/shapetf-view" ]; then
  xvfb-run -a -s "-screen 0 1600x1000x24" "$build/viewers/shapetf-view" --screenshot "$out/main-job.png"
fi

if [ -f "$data/aneurism/aneurism.raw.gz" ]; then
  "$cli" render --volume "$data/aneurism/aneurism.raw.gz" --raw-dims 256x256x256 --raw-type uint8 \
    --tf iv/tf/aneurism_vessels.iv --size 384x384 --view 30,20 --shading -o "$out/render-aneurism-shaded.png"
  "$cli" render --volume "$data/aneurism/aneurism.raw.gz" --raw-dims 256x256x256 --raw-type uint8 \
    --tf iv/tf/aneurism_vessels.iv --size 384x384 --view 30,20 --mode mip -o "$out/render-aneurism-mip.png"
else
  echo "make-render-images: no aneurism data in $data, skipped" >&2
fi
if [ -f "$data/totalseg/ct_cropped.nii.gz" ]; then
  "$cli" render --volume "$data/totalseg/ct_cropped.nii.gz" --tf iv/tf/cta_01.iv --size 384x384 --view 20,10 \
    --shading -o "$out/render-totalseg-cta01.png"
  # Patient orientation from the sform: anterior (face, patient's left on screen right) and left views.
  for v in anterior left superior; do
    "$cli" render --volume "$data/totalseg/ct_cropped.nii.gz" --tf iv/tf/cta_01.iv --size 256x256 --view "$v" \
      --shading -o "$out/render-totalseg-$v.png"
  done
else
  echo "make-render-images: no TotalSegmentator CTA in $data, skipped" >&2
fi
if [ -f "$data/headsq/quarter.nhdr" ]; then
  # headsq is not in HU (skin about 500, bone above 1150): a bone TF over its own 0..4095 range.
  cat > "$tmp/headsq-bone.iv" <<'EOF_TF'
#Inventor V2.1 ascii
SoTFParams1D {
  trapezoids [
    SoTrapezoid { lowerLeft 0.28 lowerRight 1 upperLeft 0.36 upperRight 1 height 1 isSimple TRUE
                  colors [ 0 0 0, 0.5 0.5 0.5, 1 1 1, 1 1 1, 1 1 1, 1 1 1 ] }
  ]
  dataRange 0 4095
  bitsUsed 12
}
EOF_TF
  for v in anterior left superior; do
    "$cli" render --volume "$data/headsq/quarter.nhdr" --tf "$tmp/headsq-bone.iv" --size 256x256 --view "$v" \
      --shading -o "$out/render-headsq-$v.png"
  done
else
  echo "make-render-images: no headsq in $data, skipped" >&2
fi
echo "make-render-images: wrote $(ls "$out"/render-*.png | wc -l) images to $out"
