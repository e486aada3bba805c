// The editor shows each primitive's tissue name (issue 17): one SoText2 per named primitive over
// its plateau, following SoTrapezoid::tissue, nothing for unnamed ones (Coin only, no GL).
#include "EditorRig.h"

#include <ShapeTF/core/EditorLayout.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/lists/SoPathList.h>
#include <Inventor/nodekits/SoBaseKit.h>
#include <Inventor/nodes/SoBaseColor.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodes/SoTranslation.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace shapetf;
using shapetf::test::EditorRig;

namespace {

struct Label {
  std::string text;
  SbVec3f at;   // world position of the label (its translation)
  SbColor color;
};

/// Every SoText2 the editor draws, with its position and colour (from its own separator).
std::vector<Label> texts(SoTransferEditor* editor) {
  editor->update();
  const SbBool children = SoBaseKit::isSearchingChildren();
  SoBaseKit::setSearchingChildren(TRUE);
  SoSearchAction search;
  search.setType(SoText2::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(editor);
  SoBaseKit::setSearchingChildren(children);
  std::vector<Label> out;
  const SoPathList& paths = search.getPaths();
  for (int i = 0; i < paths.getLength(); ++i) {
    const auto* path = static_cast<const SoFullPath*>(paths[i]); // through the kit's hidden parts
    auto* text = static_cast<SoText2*>(path->getTail());
    SoNode* parent = path->getLength() > 1 ? path->getNodeFromTail(1) : nullptr;
    if (!parent || !parent->isOfType(SoGroup::getClassTypeId())) continue; // not one of the editor's labels
    auto* sep = static_cast<SoGroup*>(parent);
    Label l;
    for (int k = 0; k < text->string.getNum(); ++k) l.text += text->string[k].getString();
    for (int c = 0; c < sep->getNumChildren(); ++c) {
      SoNode* n = sep->getChild(c);
      if (n->isOfType(SoTranslation::getClassTypeId())) l.at = static_cast<SoTranslation*>(n)->translation.getValue();
      if (n->isOfType(SoBaseColor::getClassTypeId())) l.color = static_cast<SoBaseColor*>(n)->rgb[0];
    }
    out.push_back(l);
  }
  return out;
}

std::vector<Label> named(const std::vector<Label>& all, const std::string& text) {
  std::vector<Label> out;
  for (const Label& l : all)
    if (l.text == text) out.push_back(l);
  return out;
}

} // namespace

TEST_CASE("each named primitive shows its tissue name over its plateau", "[editor][tissue]") {
  TransferFunction tf = test::sampleTransferFunction();
  tf.trapezoids[0].tissue = "vessels";
  EditorRig rig(tf);
  const std::vector<Label> before = texts(rig.editor);
  const auto vessels = named(before, "vessels");
  REQUIRE(vessels.size() == 1);
  // Zoom 1: view x = position. Over the plateau 0.2..0.3, just above the top edge (height 0.6)
  // and its corner draggers (half size 0.015).
  CHECK(vessels[0].at[0] == Approx(0.25f).margin(1e-4));
  const float top = 0.6f * layout::kCurveHeight;
  CHECK(vessels[0].at[1] > top + 0.015f);
  CHECK(vessels[0].at[1] < top + 0.03f);
  for (const Label& l : before) CHECK(!l.text.empty()); // the unnamed trapezoid draws no (empty) label

  SECTION("the label follows the field") {
    rig.params->getTrapezoid(0)->tissue = "arteries";
    const std::vector<Label> renamed = texts(rig.editor);
    CHECK(named(renamed, "vessels").empty());
    CHECK(named(renamed, "arteries").size() == 1);
    CHECK(renamed.size() == before.size());
    rig.params->getTrapezoid(1)->tissue = "bone";
    const std::vector<Label> two = texts(rig.editor);
    REQUIRE(named(two, "bone").size() == 1);
    CHECK(named(two, "bone")[0].at[0] == Approx(0.7f).margin(1e-4));
    CHECK(two.size() == before.size() + 1);
    rig.params->getTrapezoid(0)->tissue = "";
    const std::vector<Label> cleared = texts(rig.editor);
    CHECK(named(cleared, "arteries").empty());
    CHECK(cleared.size() == before.size());
  }

  SECTION("selected amber, inactive dark grey, outside the window none") {
    const SbColor normal = vessels[0].color;
    rig.editor->selected = 0;
    const SbColor selected = named(texts(rig.editor), "vessels")[0].color;
    CHECK(selected != normal);
    CHECK(selected[0] > selected[2] + 0.3f); // amber: much more red than blue
    rig.editor->selected = -1;
    rig.params->getTrapezoid(0)->active = FALSE;
    const SbColor inactive = named(texts(rig.editor), "vessels")[0].color;
    CHECK(inactive[0] < normal[0] - 0.2f);
    // Zoomed 4x at the right end: window [0.75, 1] holds neither plateau (0.2..0.3).
    rig.editor->zoom = 4.0f;
    rig.editor->scroll = 1.0f;
    CHECK(named(texts(rig.editor), "vessels").empty());
  }

  SECTION("near opacity 1 the name goes under the top edge, inside the curve area") {
    rig.params->getTrapezoid(0)->height = 1.0f;
    const auto high = named(texts(rig.editor), "vessels");
    REQUIRE(high.size() == 1);
    CHECK(high[0].at[1] < layout::kCurveHeight - 0.015f);
    CHECK(high[0].at[1] > layout::kCurveHeight - 0.05f);
  }

  SECTION("names that would overlap step apart") {
    rig.params->getTrapezoid(1)->setFromModel(tf.trapezoids[0]); // the same place
    rig.params->getTrapezoid(1)->tissue = "vessels";
    const auto both = named(texts(rig.editor), "vessels");
    REQUIRE(both.size() == 2);
    CHECK(both[0].at[0] == Approx(both[1].at[0]));
    CHECK(std::fabs(both[0].at[1] - both[1].at[1]) >= 0.012f); // a line apart (11 pixels at 694 per unit)
  }
}
