#include <ShapeTF/elements/SoVolumeOrientationScope.h>

#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>

#include <Inventor/SbMatrix.h>
#include <Inventor/elements/SoModelMatrixElement.h>
#include <Inventor/misc/SoState.h>

SoVolumeOrientationScope::SoVolumeOrientationScope(SoState* state, SoNode* node) {
  if (!state || !state->isElementEnabled(SoLoadedVolumeElement::getClassStackIndex()) ||
      !state->isElementEnabled(SoModelMatrixElement::getClassStackIndex()))
    return;
  const auto volume = SoLoadedVolumeElement::getVolume(state);
  if (!volume || shapetf::hasIdentityOrientation(*volume)) return;
  const shapetf::Matrix4 m = shapetf::volumeOrientationMatrix(*volume);
  state->push();
  state_ = state;
  SoModelMatrixElement::mult(state, node,
                             SbMatrix(m[0][0], m[0][1], m[0][2], m[0][3], m[1][0], m[1][1], m[1][2], m[1][3], m[2][0],
                                      m[2][1], m[2][2], m[2][3], m[3][0], m[3][1], m[3][2], m[3][3]));
}

SoVolumeOrientationScope::~SoVolumeOrientationScope() {
  if (state_) state_->pop();
}
