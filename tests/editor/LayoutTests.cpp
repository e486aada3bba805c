// The editor's labels at viewport sizes from 400 x 200 to 2560 x 1440 and in narrow regions: no
// two label boxes intersect (boxes from the text extents Coin reports, SoGetBoundingBoxAction on
// each SoText2), no label covers a colourbar or a slider track, and nothing leaves the viewport.
#include "EditorRig.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SbBox.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/nodekits/SoBaseKit.h>
#include <Inventor/nodes/SoFont.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace shapetf;

namespace {

struct Label {
  std::string text;
  SbBox2f box; // pixels
  float font = 0.0f;
};

SbBox2f toPixels(const SbViewVolume& vv, const SbVec2s& size, const SbBox3f& world) {
  SbBox2f out;
  SbVec3f lo = world.getMin(), hi = world.getMax();
  for (const SbVec3f& p : {lo, hi}) {
    SbVec3f s;
    vv.projectToScreen(p, s);
    out.extendBy(SbVec2f(s[0] * size[0], s[1] * size[1]));
  }
  return out;
}

std::vector<Label> labels(test::EditorRig& rig, const SbViewVolume& vv) {
  SoBaseKit::setSearchingChildren(TRUE);
  SoSearchAction search;
  search.setType(SoText2::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(rig.root);
  std::vector<Label> out;
  const SbVec2s size = rig.viewport.getViewportSizePixels();
  for (int i = 0; i < search.getPaths().getLength(); ++i) {
    auto* path = static_cast<SoFullPath*>(search.getPaths()[i]);
    auto* text = static_cast<SoText2*>(path->getTail());
    SoGetBoundingBoxAction bbox(rig.viewport);
    bbox.apply(path);
    Label l;
    l.text = text->string[0].getString();
    l.box = toPixels(vv, size, bbox.getBoundingBox());
    auto* parent = static_cast<SoGroup*>(path->getNodeFromTail(1));
    for (int k = 0; k < parent->getNumChildren(); ++k)
      if (parent->getChild(k)->isOfType(SoFont::getClassTypeId())) l.font = static_cast<SoFont*>(parent->getChild(k))->size.getValue();
    out.push_back(l);
  }
  return out;
}

bool overlap(const SbBox2f& a, const SbBox2f& b) {
  return a.getMin()[0] < b.getMax()[0] && b.getMin()[0] < a.getMax()[0] && a.getMin()[1] < b.getMax()[1] &&
         b.getMin()[1] < a.getMax()[1];
}

void hover(test::EditorRig& rig, SbVec2s at) {
  SoLocation2Event e;
  e.setPosition(at);
  SoHandleEventAction action(rig.viewport);
  action.setEvent(&e);
  action.apply(rig.root);
}

// Lays the editor out in a w x h viewport (an event and a bounding-box action carry the size),
// with a read-out showing, and checks every label. Returns the tick labels' font size.
float checkLayout(int w, int h, float zoom) {
  TransferFunction tf = test::sampleTransferFunction();
  tf.trapezoids[1].active = false;
  test::EditorRig rig(tf);
  rig.viewport = SbViewportRegion(static_cast<short>(w), static_cast<short>(h));
  rig.editor->zoom = zoom;
  rig.editor->selected = 0;
  hover(rig, SbVec2s(0, 0)); // the editor takes the viewport from the event's action
  const SbViewVolume vv = [&] {
    const float aspect = float(w) / float(h);
    SbViewVolume v = rig.editor->getCamera()->getViewVolume(aspect);
    if (aspect < 1.0f) v.scale(1.0f / aspect);
    return v;
  }();
  SbVec3f screen;
  vv.projectToScreen(SbVec3f(0.999f, 0.49f, 0), screen); // the longest read-out: at the right end
  hover(rig, SbVec2s(static_cast<short>(screen[0] * w), static_cast<short>(screen[1] * h)));
  REQUIRE(rig.editor->pointerInside.getValue());
  const std::vector<Label> all = labels(rig, vv);
  INFO("viewport " << w << " x " << h << ", zoom " << zoom);
  if (std::getenv("SHAPETF_PRINT_LABELS")) {
    for (const Label& l : all)
      std::printf("%dx%d %-28s font %4.1f  %7.1f %7.1f .. %7.1f %7.1f\n", w, h, l.text.c_str(), l.font, l.box.getMin()[0],
                  l.box.getMin()[1], l.box.getMax()[0], l.box.getMax()[1]);
  }
  REQUIRE(all.size() >= 10);
  // The bars and tracks that labels must keep clear of, in pixels.
  namespace L = layout;
  const SbVec2s size(static_cast<short>(w), static_cast<short>(h));
  auto rect = [&](float x0, float y0, float x1, float y1) {
    return toPixels(vv, size, SbBox3f(x0, y0, 0, x1, y1, 0));
  };
  const SbBox2f keepClear[] = {rect(0, L::kBarABottom, 1, L::kBarATop), rect(0, L::kBarBBottom, 1, L::kBarBTop),
                               rect(0, L::kBarCBottom, 1, L::kBarCTop),
                               rect(L::kScrollTrackLeft, L::kSliderBottom, L::kScrollTrackRight, L::kSliderTop),
                               rect(L::kZoomTrackLeft - 0.011f, L::kSliderBottom, L::kZoomTrackRight + 0.011f, L::kSliderTop),
                               rect(0, 0, 1, L::kCurveHeight)};
  bool readout = false, units = false, zoomLabel = false;
  float tickFont = 0.0f;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Label& a = all[i];
    INFO("label \"" << a.text << "\" at " << a.box.getMin()[0] << "," << a.box.getMin()[1] << " .. " << a.box.getMax()[0]
                    << "," << a.box.getMax()[1]);
    REQUIRE(!a.box.isEmpty());
    CHECK(a.box.getMin()[0] >= -0.5f);
    CHECK(a.box.getMin()[1] >= -0.5f);
    CHECK(a.box.getMax()[0] <= w + 0.5f);
    CHECK(a.box.getMax()[1] <= h + 0.5f);
    CHECK(a.font >= 5.0f);
    for (std::size_t j = i + 1; j < all.size(); ++j) {
      INFO("and \"" << all[j].text << "\" at " << all[j].box.getMin()[0] << "," << all[j].box.getMin()[1] << " .. "
                    << all[j].box.getMax()[0] << "," << all[j].box.getMax()[1]);
      CHECK_FALSE(overlap(a.box, all[j].box));
    }
    for (const SbBox2f& r : keepClear) CHECK_FALSE(overlap(a.box, r));
    readout = readout || a.text.find("opacity ") != std::string::npos;
    units = units || a.text == "HU";
    zoomLabel = zoomLabel || a.text.find("x") == a.text.size() - 1;
    if (a.text == "0" || a.text == "1000" || a.text == "2000") tickFont = std::max(tickFont, a.font);
  }
  CHECK(readout);
  CHECK(units);
  CHECK(zoomLabel);
  // The whole layout rectangle is visible: nothing is cropped.
  const SbBox2f all2 = rect(L::kViewLeft, L::kViewBottom, L::kViewRight, L::kViewTop);
  CHECK(all2.getMin()[0] >= -0.5f);
  CHECK(all2.getMax()[0] <= w + 0.5f);
  CHECK(all2.getMin()[1] >= -0.5f);
  CHECK(all2.getMax()[1] <= h + 0.5f);
  return tickFont;
}

} // namespace

TEST_CASE("no labels overlap at five viewport sizes from 400 x 200 to 2560 x 1440", "[editor][layout]") {
  const int sizes[5][2] = {{400, 200}, {800, 400}, {1280, 720}, {1920, 1080}, {2560, 1440}};
  std::vector<float> fonts;
  for (const auto& s : sizes) fonts.push_back(checkLayout(s[0], s[1], 1.0f));
  CHECK(fonts.front() < fonts.back()); // small editors get smaller labels
  checkLayout(1280, 720, 21.0f);       // "zoom 21.0x" and the finest tick labels
}

TEST_CASE("narrow regions shrink the labels instead of cropping the editor", "[editor][layout]") {
  const float wide = checkLayout(1200, 600, 1.0f);
  const float narrow = checkLayout(500, 600, 1.0f);
  CHECK(narrow < wide);
  checkLayout(400, 500, 4.0f);
}
