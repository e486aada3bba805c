#include <ShapeTF/elements/SoLoadedVolumeElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoPickAction.h>

SO_ELEMENT_SOURCE(SoLoadedVolumeElement);

void SoLoadedVolumeElement::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_ELEMENT_INIT_CLASS(SoLoadedVolumeElement, SoReplacedElement);
  SO_ENABLE(SoGLRenderAction, SoLoadedVolumeElement);
  SO_ENABLE(SoGetBoundingBoxAction, SoLoadedVolumeElement);
  SO_ENABLE(SoCallbackAction, SoLoadedVolumeElement);
  SO_ENABLE(SoPickAction, SoLoadedVolumeElement);
}

SoLoadedVolumeElement::~SoLoadedVolumeElement() = default;

void SoLoadedVolumeElement::init(SoState* state) {
  SoReplacedElement::init(state);
  volume_.reset();
  revision_ = 0;
}

void SoLoadedVolumeElement::push(SoState* state) {
  SoReplacedElement::push(state);
  const auto* below = static_cast<const SoLoadedVolumeElement*>(getNextInStack());
  volume_ = below->volume_;
  revision_ = below->revision_;
}

void SoLoadedVolumeElement::set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Volume> volume,
                                std::uint64_t revision) {
  auto* e = static_cast<SoLoadedVolumeElement*>(SoReplacedElement::getElement(state, classStackIndex, node));
  if (!e) return;
  e->volume_ = std::move(volume);
  e->revision_ = revision;
}

std::shared_ptr<const shapetf::Volume> SoLoadedVolumeElement::getVolume(SoState* state) {
  const auto* e = static_cast<const SoLoadedVolumeElement*>(getConstElement(state, classStackIndex));
  return e ? e->volume_ : nullptr;
}

std::uint64_t SoLoadedVolumeElement::getRevision(SoState* state) {
  const auto* e = static_cast<const SoLoadedVolumeElement*>(getConstElement(state, classStackIndex));
  return e ? e->revision_ : 0;
}
