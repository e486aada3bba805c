#pragma once
/// \file
/// SoTFVolumeDetail: what an SoRayPickAction found inside a volume drawn by SoVolumeSlicer or
/// SoVolumeRaycaster (both SoTFVolumeShape nodes).
///
/// The picked point of such a node carries this detail (SoPickedPoint::getDetail()): the first
/// sample along the pick ray whose classified opacity passes the node's pickThreshold (see
/// SoTFVolumeShape and core/VolumePick.h). Named so that it collides with neither SIM Voleon's nor
/// VolumeViz's detail classes (SoVolumeRenderDetail, SoVolumeDetail, ...).
///
/// A default-constructed detail (as Coin's type system creates it) holds voxel (0, 0, 0), value 0,
/// transparent black and the origin.

#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbVec3f.h>
#include <Inventor/SbVec3i32.h>
#include <Inventor/SbVec4f.h>
#include <Inventor/details/SoDetail.h>
#include <Inventor/details/SoSubDetail.h>

/// The voxel, value, colour and position of a pick in a volume; see the file description.
class SHAPETF_EXPORT SoTFVolumeDetail : public SoDetail {
  SO_DETAIL_HEADER(SoTFVolumeDetail);

public:
  /// Registers the class with Coin's type system (SoTFVolumeShape::initClass() calls it).
  static void initClass();
  SoTFVolumeDetail();
  ~SoTFVolumeDetail() override;
  /// A new detail with the same contents (Coin copies details with the picked point).
  SoDetail* copy() const override;

  /// Index (i, j, k) of the voxel whose cell holds the picked sample; each in [0, dims - 1].
  const SbVec3i32& getVoxel() const { return voxel_; }
  /// The value interpolated at the picked sample, in data units (HU for CT; see getUnit()):
  /// the value that was classified.
  float getValue() const { return value_; }
  /// The value of voxel getVoxel() itself, in data units.
  float getVoxelValue() const { return voxelValue_; }
  /// The volume's unit ("HU", or empty when unknown; shapetf::Volume::unit).
  const char* getUnit() const { return unit_; }
  /// The LUT's colour (r, g, b, not premultiplied) and alpha at the sample, each in [0, 1]; the
  /// alpha is the table's own, not corrected for a sample distance.
  const SbVec4f& getRgba() const { return rgba_; }
  /// The sample in the node's object space in mm (the volume's box centred on the origin, with
  /// the patient orientation applied about the centre, as drawn); SoPickedPoint::getPoint() is
  /// the same point in world space.
  const SbVec3f& getObjectPosition() const { return objectPosition_; }
  /// The sample in the patient frame (DICOM LPS, mm) with the file's orientation and origin
  /// (shapetf::Volume::direction, origin): what a DICOM viewer shows for that point.
  const SbVec3f& getPatientPosition() const { return patientPosition_; }

  /// Sets everything at once (the volume nodes' rayPick). `unit` is copied (up to 15 characters).
  void setPick(const SbVec3i32& voxel, float value, float voxelValue, const char* unit, const SbVec4f& rgba,
               const SbVec3f& objectPosition, const SbVec3f& patientPosition);

private:
  SbVec3i32 voxel_{0, 0, 0};
  float value_ = 0.0f;
  float voxelValue_ = 0.0f;
  char unit_[16] = {0};
  SbVec4f rgba_{0.0f, 0.0f, 0.0f, 0.0f};
  SbVec3f objectPosition_{0.0f, 0.0f, 0.0f};
  SbVec3f patientPosition_{0.0f, 0.0f, 0.0f};
};
