#pragma once
/// \file
/// A procedural CT-angiography head in Hounsfield units: the built-in volume wherever no file is
/// given, and the data of the always-run tests and renderer images.
///
/// Shape: `size` x `size` x `size` voxels, isotropic spacing 250 mm / size, so the field of view is
/// 250 mm and the head (an ellipsoid 200 mm wide in x, 230 mm deep in y, 210 mm high in z) fills
/// most of it. Patient axes: x to the patient's left, y anterior (nose at +y), z superior. The
/// position of voxel (i, j, k) is ((i + 0.5) - size/2) * spacing on each axis: the volume is
/// centred on the origin (the same convention as volumeModelMatrix()).
///
/// Tissues, each value before noise (the noise adds an integer in [-kHeadPhantomNoise,
/// +kHeadPhantomNoise] to every voxel that is not air):
///   - air outside the head: exactly -1000 HU (no noise, so the background is flat);
///   - scalp, the outer 4 mm: 40 HU;
///   - skull, the next 7 mm (at least 2.5 voxels on coarse grids): 1800 HU at its outer and inner
///     surfaces falling to 1000 HU in the middle (cortical tables around the diploe);
///   - brain: 30 HU;
///   - contrast-filled arteries, tubes 1.6-2.6 mm in radius (at least 0.8 voxels): 450 HU on the
///     centre line falling to 200 HU at the wall. They form a ring in the plane z = -30 mm (a circle
///     of Willis) fed by two internal carotids with a siphon bend and a basilar artery from below,
///     with middle, anterior and posterior cerebral arteries leaving it;
///   - an aneurysm sac, a sphere of radius 7 mm on the front of the ring at (0, 32, -26) mm, with
///     380 HU at its centre falling to 250 HU at its wall.
/// Vessels exist only inside the brain (they never overwrite bone or scalp).
///
/// Stored values: HU + 1024 (valueOffset -1024, valueScale 1, bitsUsed 12, unit "HU"); minValue and
/// maxValue are the extremes actually present. The result depends only on (size, seed): the same
/// arguments give the same bytes on every machine (integer hash noise, no library random engine).
/// `seed` changes only the noise.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>

namespace shapetf {

constexpr int kHeadPhantomMinSize = 8;
constexpr int kHeadPhantomMaxSize = 512;
/// Largest absolute noise in HU added to tissue voxels.
constexpr int kHeadPhantomNoise = 4;
/// Field of view of the phantom along each axis, mm.
constexpr float kHeadPhantomFieldOfView = 250.0f;

/// Builds the phantom described above. Throws shapetf::Error naming the size when it is outside
/// [kHeadPhantomMinSize, kHeadPhantomMaxSize].
SHAPETF_EXPORT Volume makeHeadPhantom(int size, std::uint32_t seed = 1);

} // namespace shapetf
