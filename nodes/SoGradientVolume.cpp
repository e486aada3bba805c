#include <ShapeTF/nodes/SoGradientVolume.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/JointHistogram.h>
#include <ShapeTF/elements/SoGradientVolumeElement.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/misc/SoNotification.h>

#include <string>
#include <vector>

SO_NODE_SOURCE(SoGradientVolume);

void SoGradientVolume::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoLoadedVolumeElement::initClass();
  SoGradientVolumeElement::initClass();
  SO_NODE_INIT_CLASS(SoGradientVolume, SoNode, "Node");
  SO_ENABLE(SoGLRenderAction, SoLoadedVolumeElement);
  SO_ENABLE(SoCallbackAction, SoLoadedVolumeElement);
  SO_ENABLE(SoGLRenderAction, SoGradientVolumeElement);
  SO_ENABLE(SoCallbackAction, SoGradientVolumeElement);
}

SoGradientVolume::SoGradientVolume() {
  SO_NODE_CONSTRUCTOR(SoGradientVolume);
  SO_NODE_ADD_FIELD(histogramBins, (256));
  SO_NODE_ADD_FIELD(jointValueBins, (256));
  SO_NODE_ADD_FIELD(jointGradientBins, (128));
  SO_NODE_ADD_FIELD(threads, (0));
  SO_NODE_ADD_FIELD(gradientUnit, (""));
  SO_NODE_ADD_FIELD(magnitudeRange, (SbVec2f(0.0f, 0.0f)));
  SO_NODE_ADD_FIELD(histogram, (0.0f));
  SO_NODE_ADD_FIELD(histogramRange, (SbVec2f(0.0f, 0.0f)));
  SO_NODE_ADD_FIELD(jointHistogram, (0.0f));
  SO_NODE_ADD_FIELD(jointValueRange, (SbVec2f(0.0f, 0.0f)));
  SO_NODE_ADD_FIELD(jointGradientRange, (SbVec2f(0.0f, 0.0f)));
  SO_NODE_ADD_FIELD(jointSize, (SbVec2i32(0, 0)));
  histogram.setNum(0);
  histogram.setDefault(TRUE);
  jointHistogram.setNum(0);
  jointHistogram.setDefault(TRUE);
}

SoGradientVolume::~SoGradientVolume() = default;

bool SoGradientVolume::isOutput(const SoField* f) const {
  return f == &gradientUnit || f == &magnitudeRange || f == &histogram || f == &histogramRange || f == &jointHistogram ||
         f == &jointValueRange || f == &jointGradientRange || f == &jointSize;
}

void SoGradientVolume::notify(SoNotList* list) {
  const SoField* f = list ? list->getLastField() : nullptr;
  if (!publishing_ && f && !isOutput(f)) histogramsStale_ = true;
  SoNode::notify(list);
}

void SoGradientVolume::update(const std::shared_ptr<const shapetf::Volume>& volume, std::uint64_t revision) {
  if (volume != source_ || revision != sourceRevision_) {
    source_ = volume;
    sourceRevision_ = revision;
    gradient_ = volume && !volume->empty()
                    ? std::make_shared<const shapetf::Volume>(shapetf::computeGradientMagnitude(*volume, threads.getValue()))
                    : nullptr;
    histogramsStale_ = true;
  }
  if (histogramsStale_) publishHistograms();
}

void SoGradientVolume::publishHistograms() {
  histogramsStale_ = false;
  if (!gradient_ || !source_) return;
  shapetf::Histogram h;
  shapetf::JointHistogram j;
  try {
    h = shapetf::computeGradientHistogram(*gradient_, histogramBins.getValue());
  } catch (const shapetf::Error& e) {
    SoDebugError::postWarning("SoGradientVolume", "histogramBins: %s (keeping the previous histogram)", e.what());
    h.counts.clear();
  }
  try {
    j = shapetf::computeJointHistogram(*source_, *gradient_, jointValueBins.getValue(), jointGradientBins.getValue());
  } catch (const shapetf::Error& e) {
    SoDebugError::postWarning("SoGradientVolume", "jointValueBins %d, jointGradientBins %d: %s (keeping the previous joint histogram)",
                              jointValueBins.getValue(), jointGradientBins.getValue(), e.what());
    j.counts.clear();
  }
  publishing_ = true;
  gradientUnit.setValue(gradient_->unit.c_str());
  magnitudeRange.setValue(0.0f, gradient_->maxValue);
  std::vector<SoField*> set{&gradientUnit, &magnitudeRange};
  if (!h.counts.empty()) {
    histogram.setValues(0, static_cast<int>(h.counts.size()), h.counts.data());
    histogram.setNum(static_cast<int>(h.counts.size()));
    histogramRange.setValue(h.lo, h.hi);
    set.insert(set.end(), {&histogram, &histogramRange});
  }
  if (!j.counts.empty()) {
    jointHistogram.setValues(0, static_cast<int>(j.counts.size()), j.counts.data());
    jointHistogram.setNum(static_cast<int>(j.counts.size()));
    jointValueRange.setValue(j.valueLo, j.valueHi);
    jointGradientRange.setValue(j.gradientLo, j.gradientHi);
    jointSize.setValue(j.valueBins, j.gradientBins);
    set.insert(set.end(), {&jointHistogram, &jointValueRange, &jointGradientRange, &jointSize});
  }
  for (SoField* f : set) f->setDefault(TRUE);
  publishing_ = false;
}

void SoGradientVolume::doAction(SoAction* action) {
  SoState* state = action->getState();
  const auto volume = SoLoadedVolumeElement::getVolume(state);
  const std::uint64_t revision = SoLoadedVolumeElement::getRevision(state);
  update(volume, revision);
  SoGradientVolumeElement::set(state, this, gradient_, source_, sourceRevision_);
}

void SoGradientVolume::GLRender(SoGLRenderAction* action) { SoGradientVolume::doAction(action); }
void SoGradientVolume::callback(SoCallbackAction* action) { SoGradientVolume::doAction(action); }
