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

struct Volume {
  /// Voxels along x, y, z.
  std::array<int, 3> dims{{0, 0, 0}};
  /// Voxel size along x, y, z in millimetres.
  std::array<float, 3> spacing{{1.0f, 1.0f, 1.0f}};
  std::vector<std::uint16_t> voxels;
  float valueOffset = 0.0f;
  float valueScale = 1.0f;
  /// Smallest and largest data value present (in data units, e.g. HU).
  float minValue = 0.0f;
  float maxValue = 0.0f;
  /// Bits that carry information (12 for most CT); sets the LUT size the data needs.
  int bitsUsed = 16;
  /// "HU" when the values are Hounsfield units, empty when unknown.
  std::string unit;
  /// direction[a]: the unit vector (LPS) along which index axis a (0 = i, 1 = j, 2 = k) grows.
  /// A right-handed frame has determinant +1; -1 is a mirrored voxel order, as common in files.
  std::array<std::array<float, 3>, 3> direction{{{{1.0f, 0.0f, 0.0f}}, {{0.0f, 1.0f, 0.0f}}, {{0.0f, 0.0f, 1.0f}}}};
  /// LPS position of the centre of voxel (0, 0, 0) in mm; 0 0 0 when the file gives none.
  std::array<float, 3> origin{{0.0f, 0.0f, 0.0f}};

  std::size_t voxelCount() const {
    return static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  }
  bool empty() const { return voxels.empty(); }
  std::uint16_t at(int x, int y, int z) const {
    return voxels[(static_cast<std::size_t>(z) * dims[1] + y) * dims[0] + x];
  }
  float valueAt(int x, int y, int z) const { return valueOffset + valueScale * at(x, y, z); }
};

} // namespace shapetf
