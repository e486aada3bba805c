#include <ShapeTF/nodes/SoLut.h>

#include <ShapeTF/elements/SoLutElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/errors/SoDebugError.h>

#include <cmath>
#include <vector>

SO_NODE_SOURCE(SoLut);

void SoLut::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoLutElement::initClass();
  SO_NODE_INIT_CLASS(SoLut, SoNode, "Node");
  SO_ENABLE(SoGLRenderAction, SoLutElement);
  SO_ENABLE(SoCallbackAction, SoLutElement);
}

SoLut::SoLut() {
  SO_NODE_CONSTRUCTOR(SoLut);
  SO_NODE_ADD_FIELD(inputMode, (ARRAY));
  SO_NODE_ADD_FIELD(arrayColor, (SbColor(0, 0, 0)));
  SO_NODE_ADD_FIELD(arrayAlpha, (0.0f));
  SO_NODE_ADD_FIELD(bitsUsed, (12));
  SO_NODE_ADD_FIELD(dataRange, (SbVec2f(-1024.0f, 3072.0f)));
  SO_NODE_DEFINE_ENUM_VALUE(InputMode, ARRAY);
  SO_NODE_SET_SF_ENUM_TYPE(inputMode, InputMode);
  arrayColor.setNum(0);
  arrayColor.setDefault(TRUE);
  arrayAlpha.setNum(0);
  arrayAlpha.setDefault(TRUE);
}

SoLut::~SoLut() = default;

void SoLut::notify(SoNotList* list) {
  stale_ = true;
  SoNode::notify(list);
}

void SoLut::rebuild() {
  stale_ = false;
  // Node ids are unique across the process and change on every notification, so they make
  // revisions that no other table shares.
  revision_ = getNodeId();
  std::string warnings;
  const int colors = arrayColor.getNum();
  const int alphas = arrayAlpha.getNum();
  const SbVec2f range = dataRange.getValue();
  if (colors == 0 || alphas == 0) {
    table_.reset();
    lastWarnings_.clear();
    return;
  }
  if (!std::isfinite(range[0]) || !std::isfinite(range[1]) || !(range[0] < range[1])) {
    warnings += "dataRange " + std::to_string(range[0]) + " " + std::to_string(range[1]) +
                " is not a finite range with min < max; no table. ";
    table_.reset();
  } else {
    if (colors != alphas) {
      warnings += "arrayColor has " + std::to_string(colors) + " entries but arrayAlpha " + std::to_string(alphas) +
                  "; using the first " + std::to_string(std::min(colors, alphas)) + ". ";
    }
    const int bits = bitsUsed.getValue();
    if (bits < 1 || bits > 16) {
      warnings += "bitsUsed " + std::to_string(bits) + " is outside [1, 16]. ";
    } else if (std::min(colors, alphas) != (1 << bits)) {
      warnings += "the arrays hold " + std::to_string(std::min(colors, alphas)) + " entries, not 2^bitsUsed = " +
                  std::to_string(1 << bits) + "; using them as they are. ";
    }
    std::vector<shapetf::Rgb> c(static_cast<std::size_t>(colors));
    for (int i = 0; i < colors; ++i) c[static_cast<std::size_t>(i)] = {arrayColor[i][0], arrayColor[i][1], arrayColor[i][2]};
    std::vector<float> a(arrayAlpha.getValues(0), arrayAlpha.getValues(0) + alphas);
    int bad = 0;
    for (float v : a) bad += (!std::isfinite(v) || v < 0.0f || v > 1.0f) ? 1 : 0;
    if (bad) warnings += std::to_string(bad) + " arrayAlpha entries are NaN or outside [0, 1] (NaN taken as 0, others clamped). ";
    table_ = std::make_shared<const shapetf::Classification>(shapetf::makeClassification(c, a, range[0], range[1]));
  }
  // One warning per distinct problem set, not one per frame.
  if (!warnings.empty() && warnings != lastWarnings_) SoDebugError::postWarning("SoLut", "%s", warnings.c_str());
  lastWarnings_ = warnings;
}

std::shared_ptr<const shapetf::Classification> SoLut::getTable() {
  if (stale_) rebuild();
  return table_;
}

std::uint64_t SoLut::getRevision() {
  if (stale_) rebuild();
  return revision_;
}

void SoLut::doAction(SoAction* action) {
  if (stale_) rebuild();
  SoLutElement::set(action->getState(), this, table_, revision_);
}

void SoLut::GLRender(SoGLRenderAction* action) { doAction(action); }

void SoLut::callback(SoCallbackAction* action) { doAction(action); }
