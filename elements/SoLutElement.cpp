#include <ShapeTF/elements/SoLutElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>

SO_ELEMENT_SOURCE(SoLutElement);

void SoLutElement::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SO_ELEMENT_INIT_CLASS(SoLutElement, SoReplacedElement);
  SO_ENABLE(SoGLRenderAction, SoLutElement);
  SO_ENABLE(SoCallbackAction, SoLutElement);
}

SoLutElement::~SoLutElement() = default;

void SoLutElement::init(SoState* state) {
  SoReplacedElement::init(state);
  table_.reset();
  revision_ = 0;
}

void SoLutElement::push(SoState* state) {
  SoReplacedElement::push(state);
  const auto* below = static_cast<const SoLutElement*>(getNextInStack());
  table_ = below->table_;
  revision_ = below->revision_;
}

void SoLutElement::set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Classification> table,
                       std::uint64_t revision) {
  auto* e = static_cast<SoLutElement*>(SoReplacedElement::getElement(state, classStackIndex, node));
  if (!e) return;
  e->table_ = std::move(table);
  e->revision_ = revision;
}

std::shared_ptr<const shapetf::Classification> SoLutElement::getTable(SoState* state) {
  const auto* e = static_cast<const SoLutElement*>(getConstElement(state, classStackIndex));
  return e ? e->table_ : nullptr;
}

std::uint64_t SoLutElement::getRevision(SoState* state) {
  const auto* e = static_cast<const SoLutElement*>(getConstElement(state, classStackIndex));
  return e ? e->revision_ : 0;
}
