#pragma once
/// \file
/// A procedural CT-angiography head in Hounsfield units: the built-in volume wherever no file is
/// given, and the data of the always-run tests and renderer images.
///
/// Shape: `size` x `size` x `size` voxels, isotropic spacing 250 mm / size, so the field of view is
/// 250 mm and the head (an ellipsoid 200 mm wide in x, 230 mm deep in y, 210 mm high in z) fills
/// most of it. Patient axes are DICOM's LPS, as every reader's (Volume::direction is the identity):
/// x to the patient's left, y posterior (the nose at -y), z superior. The position of voxel
/// (i, j, k) is ((i + 0.5) - size/2) * spacing on each axis: the volume is centred on the origin
/// (the same convention as volumeModelMatrix()).
///
/// Tissues, each value before blur and noise:
///   - air outside the head: -1000 HU (no noise where the value is exactly -1000, so the background
///     is flat);
///   - scalp, the outer 4 mm: 40 HU;
///   - skull, the next 7 mm (at least 2.5 voxels on coarse grids): 1800 HU at its outer and inner
///     surfaces falling to 1000 HU in the middle (cortical tables around the diploe);
///   - brain: 30 HU;
///   - contrast-filled arteries, tubes 1.6-2.6 mm in radius (at least 0.8 voxels): 450 HU on the
///     centre line falling to 200 HU at the wall. They form a ring in the plane z = -30 mm (a circle
///     of Willis) fed by two internal carotids with a siphon bend and a basilar artery from below,
///     with middle, anterior and posterior cerebral arteries leaving it;
///   - an aneurysm sac, a sphere of radius 7 mm on the front of the ring at (0, -32, -26) mm, with
///     380 HU at its centre falling to 250 HU at its wall.
/// Vessels exist only inside the brain (they never overwrite bone or scalp).
///
/// Image formation, as a scanner's (HeadPhantomOptions): each voxel is the mean of the tissue
/// values over its cubic footprint (partial volume: the exact fraction of the voxel cube on each
/// side of the locally planar head, skull and brain surfaces, and a 4 x 4 x 4 supersampling of
/// the voxels that a vessel touches), then a Gaussian point-spread function of 1 voxel FWHM, then
/// integer noise in [-kHeadPhantomNoise, +kHeadPhantomNoise] HU on every voxel not exactly -1000
/// (never below -1000 HU: air is the floor).
/// Coverage: a clinical aneurysm CTA's scan range, from below the skull base to z = +5 mm (35 mm
/// above the circle of Willis; kHeadPhantomCtaTop): above it every voxel is -1000 HU (outside the
/// scan), so the skull is open at the top and the vessels are seen from above. FULL_HEAD keeps the
/// skull cap.
///
/// Stored values: HU + 1024 (valueOffset -1024, valueScale 1, bitsUsed 12, unit "HU"); minValue and
/// maxValue are the extremes actually present. The result depends only on the options: the same
/// options give the same bytes on every machine (integer hash noise, fixed arithmetic order, no
/// threads or library random engine). `seed` changes only the noise.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <vector>

namespace shapetf {

/// Smallest phantom, voxels per axis.
constexpr int kHeadPhantomMinSize = 8;
/// Largest phantom, voxels per axis.
constexpr int kHeadPhantomMaxSize = 512;
/// Largest absolute noise in HU added to tissue voxels.
constexpr int kHeadPhantomNoise = 4;
/// Field of view of the phantom along each axis, mm.
constexpr float kHeadPhantomFieldOfView = 250.0f;
/// Top of the CTA scan range, z in mm (the circle of Willis lies at z = -30 mm).
constexpr float kHeadPhantomCtaTop = 5.0f;

/// What the scan covers.
enum class HeadPhantomCoverage {
  CTA,      ///< skull base to just above the circle of Willis (z <= kHeadPhantomCtaTop); the default
  FULL_HEAD ///< the whole head, skull cap included
};

/// Tissue classes of the label volume, one byte per voxel.
enum class HeadPhantomLabel : std::uint8_t { AIR = 0, SCALP = 1, BONE = 2, BRAIN = 3, VESSEL = 4, ANEURYSM = 5 };

/// How a phantom is built (makeHeadPhantomImage()).
struct HeadPhantomOptions {
  /// Voxels per axis, kHeadPhantomMinSize..kHeadPhantomMaxSize.
  int size = 128;
  /// Changes only the noise.
  std::uint32_t seed = 1;
  /// What the scan covers.
  HeadPhantomCoverage coverage = HeadPhantomCoverage::CTA;
  /// Mean over each voxel's footprint (true) or the tissue at the voxel centre (false: the
  /// stair-stepped, point-sampled phantom, for comparisons).
  bool partialVolume = true;
  /// Full width at half maximum of the Gaussian point-spread function in voxels, 0..4; 0 = none.
  float psfFwhmVoxels = 1.0f;
  /// Adds the integer hash noise (false: noise-free values, e.g. to compare with an analytic mean).
  bool noise = true;
};

/// A phantom with its ground truth.
struct HeadPhantomImage {
  /// The CT volume, in HU.
  Volume volume;
  /// One HeadPhantomLabel per voxel, in the voxel order of `volume`: the tissue at the voxel centre
  /// (AIR outside the scan range). VESSEL and ANEURYSM only inside the brain.
  std::vector<std::uint8_t> labels;
};

/// Builds the phantom described above with the default options and this size and seed. Throws
/// shapetf::Error naming the size when it is outside [kHeadPhantomMinSize, kHeadPhantomMaxSize].
SHAPETF_EXPORT Volume makeHeadPhantom(int size, std::uint32_t seed = 1);

/// The phantom with these options. Throws shapetf::Error naming a bad size or PSF width.
SHAPETF_EXPORT Volume makeHeadPhantom(const HeadPhantomOptions& options);

/// The phantom and its label volume, built in one pass.
SHAPETF_EXPORT HeadPhantomImage makeHeadPhantomImage(const HeadPhantomOptions& options);

} // namespace shapetf
