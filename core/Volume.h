#pragma once
/// \file
/// A scalar volume in memory, the one copy that loaders fill and the renderer reads.
///
/// Voxels are stored as 16-bit unsigned integers, x fastest, then y, then z; the data value of a
/// stored value s is `valueOffset + valueScale * s` (for CT in HU: offset -1024 or the rescale
/// intercept, scale 1 or the rescale slope). 8-, 12- and 16-bit data keep every value exactly;
/// float data is quantized to 16 bits over its range.
///
/// Patient orientation: ShapeTF's patient frame is DICOM's LPS, in mm: +x towards the patient's
/// left, +y posterior, +z superior. `direction` and `origin` place the voxel grid in it, as the
/// file says (NIfTI sform, else qform, converted from RAS; NRRD space directions and space origin;
/// DICOM ImageOrientationPatient and ImagePositionPatient); raw files and files without an
/// orientation keep the identity: index axes i, j, k along x, y, z. The phantom is built in LPS.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shapetf {

/// A scalar volume: dimensions, spacing, the 16-bit stored voxels and how they map to data values,
/// and the patient orientation. A plain value with no invariants enforced by the type: loaders
/// fill it consistently (voxels.size() == voxelCount()), and a const Volume is safe to read from
/// any number of threads (the renderers share one through std::shared_ptr<const Volume>).
struct Volume {
  /// Voxels along x, y, z (index axes i, j, k). Default 0 0 0 (no volume); loaders give each in
  /// [1, 65536] with at most 2^31 voxels in all (io/VolumeLoadOptions.h).
  std::array<int, 3> dims{{0, 0, 0}};
  /// Voxel size along x, y, z in millimetres; loaders give finite values > 0. Default 1 1 1.
  std::array<float, 3> spacing{{1.0f, 1.0f, 1.0f}};
  /// Stored values, x fastest, then y, then z: voxel (x, y, z) is element (z dims[1] + y) dims[0]
  /// + x. Holds voxelCount() entries, or none for an empty volume.
  std::vector<std::uint16_t> voxels;
  /// Data value of stored value s: valueOffset + valueScale * s (data units, HU for CT). Default 0.
  float valueOffset = 0.0f;
  /// Data units per stored step, > 0 from the loaders except for a constant float volume whose
  /// value is not a whole number (there 0: every voxel is valueOffset). Default 1.
  float valueScale = 1.0f;
  /// Smallest data value present (in data units, e.g. HU): the data value of the smallest stored
  /// value. Default 0.
  float minValue = 0.0f;
  /// Largest data value present, as minValue. Default 0.
  float maxValue = 0.0f;
  /// Bits that carry information (12 for most CT), 1..16; sets the LUT size the data needs (2^bitsUsed
  /// entries). Every stored value is below 2^bitsUsed. Default 16.
  int bitsUsed = 16;
  /// "HU" when the values are Hounsfield units (the phantom, DICOM of Modality CT), empty when
  /// unknown (RAW, NRRD, NIfTI, other DICOM modalities); a derived volume names its own unit (the
  /// gradient volume of core/GradientVolume.h: this unit + "/mm"). Default "".
  std::string unit;
  /// direction[a]: the unit vector (LPS) along which index axis a (0 = i, 1 = j, 2 = k) grows.
  /// A right-handed frame has determinant +1; -1 is a mirrored voxel order, as common in files.
  /// Default the identity.
  std::array<std::array<float, 3>, 3> direction{{{{1.0f, 0.0f, 0.0f}}, {{0.0f, 1.0f, 0.0f}}, {{0.0f, 0.0f, 1.0f}}}};
  /// LPS position of the centre of voxel (0, 0, 0) in mm; 0 0 0 when the file gives none.
  std::array<float, 3> origin{{0.0f, 0.0f, 0.0f}};

  /// dims[0] * dims[1] * dims[2], computed in size_t (no int overflow for loader-sized volumes).
  std::size_t voxelCount() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  }
  /// True when there are no voxels (dims are not looked at).
  bool empty() const { return voxels.empty(); }
  /// Stored value of voxel (x, y, z); each index must lie in [0, dims - 1] (not checked).
  std::uint16_t at(int x, int y, int z) const {
    return voxels[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x];
  }
  /// Data value of voxel (x, y, z): valueOffset + valueScale * at(x, y, z) (indices not checked).
  float valueAt(int x, int y, int z) const { return valueOffset + valueScale * at(x, y, z); }
};

} // namespace shapetf
