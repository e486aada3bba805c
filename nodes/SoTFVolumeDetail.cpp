#include <ShapeTF/nodes/SoTFVolumeDetail.h>

#include <cstring>

SO_DETAIL_SOURCE(SoTFVolumeDetail);

void SoTFVolumeDetail::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_DETAIL_INIT_CLASS(SoTFVolumeDetail, SoDetail);
}

SoTFVolumeDetail::SoTFVolumeDetail() = default;
SoTFVolumeDetail::~SoTFVolumeDetail() = default;

SoDetail* SoTFVolumeDetail::copy() const { return new SoTFVolumeDetail(*this); }

void SoTFVolumeDetail::setPick(const SbVec3i32& voxel, float value, float voxelValue, const char* unit,
                               const SbVec4f& rgba, const SbVec3f& objectPosition, const SbVec3f& patientPosition) {
  voxel_ = voxel;
  value_ = value;
  voxelValue_ = voxelValue;
  std::memset(unit_, 0, sizeof unit_);
  if (unit) std::strncpy(unit_, unit, sizeof unit_ - 1);
  rgba_ = rgba;
  objectPosition_ = objectPosition;
  patientPosition_ = patientPosition;
}
