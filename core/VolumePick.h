#pragma once
/// \file
/// Picking in a classified volume: the first point along a ray where the volume is visibly there.
///
/// The ray is given in the volume's object space: the centred box of shapetf::volumeBox() (mm,
/// axes along the voxel index axes i, j, k, before the patient orientation that the renderers
/// apply about the box centre). It is marched through the box at a fixed step; at each sample the
/// stored value is interpolated trilinearly between the eight nearest voxel centres (clamped to
/// the border voxels, as the renderers' textures) and post-classified through the table
/// (shapetf::classify at shapetf::lutIndexMap, core/Classification.h). The hit is the first sample
/// whose table alpha is at least the threshold and above 0; the alpha is the table's own (that of
/// a layer one opacity unit thick), not corrected for the step, so the hit does not depend on the
/// step or on the renderer's settings. Samples outside any clip plane are skipped.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <limits>
#include <optional>
#include <vector>

namespace shapetf {

/// How pickVolume() marches.
struct VolumePickOptions {
  /// A sample is hit when its table alpha is >= this and > 0. In [0, 1]; values outside are
  /// clamped, NaN is taken as 0 (the caller warns). Default 0.1.
  float opacityThreshold = 0.1f;
  /// Distance between samples as a fraction of the smallest voxel spacing, in [0.01, 4]
  /// (clamped; NaN gives 0.25). Default 0.25: a quarter voxel.
  float stepVoxels = 0.25f;
  /// Planes in object space as (a, b, c, d): a sample is kept where a x + b y + c z + d >= 0
  /// (GL's clip-plane form). Default none.
  std::vector<std::array<float, 4>> clipPlanes;
  /// Only distances along the normalized ray from minDistance on are sampled (mm from the ray
  /// origin; below 0 taken as 0). Default 0: the ray starts at its origin.
  float minDistance = 0.0f;
  /// Only distances up to maxDistance are sampled (mm). Default infinity.
  float maxDistance = std::numeric_limits<float>::infinity();
};

/// The sample that pickVolume() found.
struct VolumePickHit {
  /// Distance from the ray origin along the normalized direction, mm.
  float distance = 0.0f;
  /// The sample in object space (the centred box), mm.
  Vec3 position;
  /// The sample in the patient frame (LPS, mm), with the file's orientation and origin
  /// (Volume::direction, Volume::origin): the coordinates a DICOM viewer shows.
  Vec3 patientPosition;
  /// Index (i, j, k) of the voxel whose cell contains the sample, each in [0, dims - 1].
  std::array<int, 3> voxel{{0, 0, 0}};
  /// The interpolated value at the sample in data units (HU for CT): what was classified.
  float value = 0.0f;
  /// The value of voxel `voxel` in data units.
  float voxelValue = 0.0f;
  /// The table's colour and alpha at the sample (not premultiplied, alpha not step-corrected).
  Rgba rgba;
};

/// Marches the ray (origin, direction; object space, direction of any non-zero length) through
/// the volume's box as described in the file comment. Returns no hit for an empty volume or table,
/// a zero or non-finite direction, a ray that misses the box or the distance range, or when no
/// sample passes the threshold.
SHAPETF_EXPORT std::optional<VolumePickHit> pickVolume(const Volume& volume, const Classification& table, Vec3 origin,
                                                       Vec3 direction, const VolumePickOptions& options = {});

/// The trilinearly interpolated stored value (not data units) at object-space point p, clamped to
/// the border voxels as above. The volume must not be empty.
SHAPETF_EXPORT float interpolatedStoredValue(const Volume& volume, Vec3 p);

} // namespace shapetf
