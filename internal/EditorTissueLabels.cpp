#include "EditorTissueLabels.h"

#include <ShapeTF/core/EditorLayout.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <vector>

namespace shapetf::internal {
namespace {

constexpr float kGapPx = 2.0f;
constexpr float kHandleClearance = 0.016f; // world: half the selected point dragger (0.015) and a bit
constexpr float kAscent = 0.8f; // of the font size, above the baseline
constexpr int kMaxSteps = 3;

struct Box {
  float left, right, bottom, top; // pixels relative to the world origin
  bool overlaps(const Box& o) const { return left < o.right && o.left < right && bottom < o.top && o.bottom < top; }
};

} // namespace

void buildTissueLabels(SoSeparator* root, const TransferFunction& tf, const EditorView& view, int selected,
                       const ScreenMetrics& m) {
  root->removeAllChildren();
  const float ppu = m.pixelsPerUnit;
  const float font = labelFont(m, layout::kSmallFont, layout::kSmallFontMin, layout::kSmallFontMax);
  const float topPx = layout::kCurveHeight * ppu;
  std::vector<Box> placed;
  for (int i = 0; i < static_cast<int>(tf.trapezoids.size()); ++i) {
    const Trapezoid& t = tf.trapezoids[i];
    if (t.tissue.empty()) continue;
    const float left = view.toView(t.upperLeft), right = view.toView(t.isSimple ? 1.0f : t.upperRight);
    if (right < 0.0f || left > 1.0f) continue;
    const float widthPx = labelWidth(t.tissue, font);
    float centrePx = 0.5f * (std::max(left, 0.0f) + std::min(right, 1.0f)) * ppu;
    if (widthPx <= ppu) centrePx = std::clamp(centrePx, 0.5f * widthPx, ppu - 0.5f * widthPx); // not cut at the ends
    const float edgePx = t.height * topPx;
    // Clear of the corner draggers, descenders included.
    const float clearPx = kHandleClearance * ppu + kGapPx;
    float baselinePx = edgePx + clearPx + 0.25f * font;
    if (baselinePx + kAscent * font > topPx) baselinePx = edgePx - clearPx - kAscent * font;
    Box box{centrePx - 0.5f * widthPx, centrePx + 0.5f * widthPx, baselinePx - 0.25f * font, baselinePx + kAscent * font};
    int steps = 0;
    auto clash = [&] { return std::any_of(placed.begin(), placed.end(), [&](const Box& b) { return b.overlaps(box); }); };
    while (clash() && steps < kMaxSteps) {
      ++steps;
      box.bottom -= font + 2.0f;
      box.top -= font + 2.0f;
      baselinePx -= font + 2.0f;
    }
    if (clash() || baselinePx < 0.0f) continue;
    placed.push_back(box);
    if (root->getNumChildren() == 0) addUnpickable(root);
    const SbColor color = i == selected ? SbColor(1.0f, 0.8f, 0.4f)
                          : t.active    ? SbColor(0.88f, 0.9f, 0.93f)
                                        : SbColor(0.55f, 0.57f, 0.61f);
    addText(root, centrePx / ppu, baselinePx / ppu, t.tissue, SoText2::CENTER, color, font);
  }
}

} // namespace shapetf::internal
