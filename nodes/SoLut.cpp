#include <ShapeTF/nodes/SoLut.h>

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/elements/SoLutElement.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoPickAction.h>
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
  SO_ENABLE(SoPickAction, SoLutElement);
}

SoLut::SoLut() {
  SO_NODE_CONSTRUCTOR(SoLut);
  SO_NODE_ADD_FIELD(inputMode, (ARRAY));
  SO_NODE_ADD_FIELD(arrayColor, (SbColor(0, 0, 0)));
  SO_NODE_ADD_FIELD(arrayAlpha, (0.0f));
  SO_NODE_ADD_FIELD(bitsUsed, (12));
  SO_NODE_ADD_FIELD(dataRange, (SbVec2f(-1024.0f, 3072.0f)));
  SO_NODE_ADD_FIELD(gradientEntries, (1));
  SO_NODE_ADD_FIELD(gradientRange, (SbVec2f(0.0f, 1000.0f)));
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
    const bool twoD = gradientEntries.getValue() != 1;
    if (bits < 1 || bits > 16) {
      warnings += "bitsUsed " + std::to_string(bits) + " is outside [1, 16]. ";
    } else if (!twoD && std::min(colors, alphas) != (1 << bits)) {
      warnings += "the arrays hold " + std::to_string(std::min(colors, alphas)) + " entries, not 2^bitsUsed = " +
                  std::to_string(1 << bits) + "; using them as they are. ";
    }
    std::vector<shapetf::Rgb> c(static_cast<std::size_t>(colors));
    for (int i = 0; i < colors; ++i) c[static_cast<std::size_t>(i)] = {arrayColor[i][0], arrayColor[i][1], arrayColor[i][2]};
    std::vector<float> a(arrayAlpha.getValues(0), arrayAlpha.getValues(0) + alphas);
    int bad = 0;
    for (float v : a) bad += (!std::isfinite(v) || v < 0.0f || v > 1.0f) ? 1 : 0;
    if (bad) warnings += std::to_string(bad) + " arrayAlpha entries are NaN or outside [0, 1] (NaN taken as 0, others clamped). ";
    if (twoD) {
      c.resize(static_cast<std::size_t>(std::min(colors, alphas)));
      a.resize(c.size());
      table_ = rebuild2D(c, a, warnings);
    } else {
      table_ = std::make_shared<const shapetf::Classification>(shapetf::makeClassification(c, a, range[0], range[1]));
    }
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

void SoLut::pick(SoPickAction* action) { doAction(action); }

std::shared_ptr<const shapetf::Classification> SoLut::rebuild2D(const std::vector<shapetf::Rgb>& c, const std::vector<float>& a,
                                                                std::string& warnings) {
  const SbVec2f range = dataRange.getValue();
  int m = gradientEntries.getValue();
  if (m < 1 || m > 4096) {
    warnings += "gradientEntries " + std::to_string(m) + " is outside [1, 4096]; using 1 (a 1D table). ";
    m = 1;
  }
  const int length = static_cast<int>(c.size());
  if (m == 1) return std::make_shared<const shapetf::Classification>(shapetf::makeClassification(c, a, range[0], range[1]));
  const int bits = bitsUsed.getValue();
  const long long expected = bits >= 1 && bits <= 16 ? (1LL << bits) * m : -1;
  if (length % m != 0) {
    warnings += "the arrays hold " + std::to_string(length) + " entries, no multiple of gradientEntries " + std::to_string(m) +
                " (expected 2^bitsUsed * gradientEntries = " + std::to_string(expected) + "); no table. ";
    return nullptr;
  }
  const int n = length / m;
  if (expected > 0 && length != expected)
    warnings += "the arrays hold " + std::to_string(length) + " entries, not 2^bitsUsed * gradientEntries = " +
                std::to_string(expected) + "; using them as " + std::to_string(n) + " value x " + std::to_string(m) +
                " gradient entries. ";
  const SbVec2f g = gradientRange.getValue();
  auto table2D = std::make_shared<const shapetf::Classification2D>(
      shapetf::makeClassification2D(c, a, n, m, range[0], range[1], g[0], g[1]));
  auto table = std::make_shared<shapetf::Classification>(shapetf::valueEnvelope(*table2D));
  if (!std::isfinite(g[0]) || !std::isfinite(g[1]) || !(g[0] < g[1])) {
    warnings += "gradientRange " + std::to_string(g[0]) + " " + std::to_string(g[1]) +
                " is not a finite range with min < max; the 2D table is not used (its value envelope is). ";
  } else {
    table->gradientTable = std::move(table2D);
  }
  return table;
}
