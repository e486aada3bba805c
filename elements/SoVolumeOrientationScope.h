#pragma once
/// \file
/// SoVolumeOrientationScope: turns the current volume into the patient frame for one node's action.
///
/// A volume node (SoVolumeSlicer) draws the volume as a box centred on the origin along the
/// voxel axes. When the volume in SoLoadedVolumeElement has a patient orientation
/// (shapetf::Volume::direction not the identity: a NIfTI sform/qform, NRRD space directions or
/// DICOM ImageOrientationPatient), this scope pushes the state and multiplies
/// SoModelMatrixElement by shapetf::volumeOrientationMatrix() (rotation or reflection about the box
/// centre, no translation), so that the patient's left, posterior and superior land on world +x,
/// +y, +z (LPS); the destructor pops the state again. With the identity, or no volume, it does
/// nothing. Used as the first statement of GLRender; the bounding box, primitives and pick of
/// SoTFVolumeShape apply the same matrix (shapetf::volumeOrientationMatrix) themselves; a
/// bounding box is the turned box, its centre stays at the origin.

#include <ShapeTF/ShapeTFExport.h>

class SoNode;
class SoState;

/// Applies the current volume's patient orientation for one scope; see the file description.
class SHAPETF_EXPORT SoVolumeOrientationScope {
public:
  /// Pushes `state` and multiplies the model matrix by the orientation of the volume in
  /// SoLoadedVolumeElement, for `node`; does nothing for the identity or no volume.
  SoVolumeOrientationScope(SoState* state, SoNode* node);
  /// Pops the state when the constructor pushed it.
  ~SoVolumeOrientationScope();
  SoVolumeOrientationScope(const SoVolumeOrientationScope&) = delete;
  SoVolumeOrientationScope& operator=(const SoVolumeOrientationScope&) = delete;

  /// True when the orientation was applied (the state was pushed).
  bool applied() const { return state_ != nullptr; }

private:
  SoState* state_ = nullptr;
};
