#include <ShapeTF/elements/SoGradientVolumeElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>

SO_ELEMENT_SOURCE(SoGradientVolumeElement);

void SoGradientVolumeElement::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_ELEMENT_INIT_CLASS(SoGradientVolumeElement, SoReplacedElement);
  SO_ENABLE(SoGLRenderAction, SoGradientVolumeElement);
  SO_ENABLE(SoCallbackAction, SoGradientVolumeElement);
}

SoGradientVolumeElement::~SoGradientVolumeElement() = default;

void SoGradientVolumeElement::init(SoState* state) {
  SoReplacedElement::init(state);
  gradient_.reset();
  source_.reset();
  sourceRevision_ = 0;
}

void SoGradientVolumeElement::push(SoState* state) {
  SoReplacedElement::push(state);
  const auto* below = static_cast<const SoGradientVolumeElement*>(getNextInStack());
  gradient_ = below->gradient_;
  source_ = below->source_;
  sourceRevision_ = below->sourceRevision_;
}

void SoGradientVolumeElement::set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Volume> gradient,
                                  std::shared_ptr<const shapetf::Volume> source, std::uint64_t sourceRevision) {
  auto* e = static_cast<SoGradientVolumeElement*>(SoReplacedElement::getElement(state, classStackIndex, node));
  if (!e) return;
  e->gradient_ = std::move(gradient);
  e->source_ = source;
  e->sourceRevision_ = sourceRevision;
}

std::shared_ptr<const shapetf::Volume> SoGradientVolumeElement::getGradientOf(SoState* state,
                                                                              const std::shared_ptr<const shapetf::Volume>& volume,
                                                                              std::uint64_t revision) {
  if (!state->isElementEnabled(classStackIndex)) return nullptr;
  const auto* e = static_cast<const SoGradientVolumeElement*>(getConstElement(state, classStackIndex));
  if (!e || !e->gradient_ || !volume) return nullptr;
  const auto source = e->source_.lock();
  return source == volume && e->sourceRevision_ == revision ? e->gradient_ : nullptr;
}
