// Keyboard shortcuts, the histogram input, the axis units, and broken replacement geometry.
#include "EditorRig.h"

#include <support/TestSupport.h>

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/draggers/SoTFScrollBarDragger.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoInput.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/nodes/SoText2.h>
#include <Inventor/nodekits/SoBaseKit.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <set>
#include <string>
#include <unistd.h>

using namespace shapetf;

namespace {

void key(test::EditorRig& rig, SoKeyboardEvent::Key k, bool ctrl = false) { rig.key(k, false, ctrl); }

std::set<std::string> labels(SoNode* root) {
  SoBaseKit::setSearchingChildren(TRUE); // look inside the kit's parts
  SoSearchAction search;
  search.setType(SoText2::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(root);
  std::set<std::string> out;
  for (int i = 0; i < search.getPaths().getLength(); ++i) {
    // A plain SoPath hides the kit's insides: its tail would be the kit.
    auto* text = static_cast<SoText2*>(static_cast<SoFullPath*>(search.getPaths()[i])->getTail());
    out.insert(text->string[0].getString());
  }
  return out;
}

} // namespace

TEST_CASE("keyboard: Delete, Ctrl+Z, Ctrl+Y, zoom and scroll keys", "[editor][keys]") {
  test::EditorRig rig(test::sampleTransferFunction());
  rig.editor->selected = 0;
  key(rig, SoKeyboardEvent::DELETE);
  CHECK(rig.model().trapezoids.size() == 1);
  key(rig, SoKeyboardEvent::Z, true);
  CHECK(rig.model().trapezoids.size() == 2);
  key(rig, SoKeyboardEvent::Y, true);
  CHECK(rig.model().trapezoids.size() == 1);
  key(rig, SoKeyboardEvent::Z); // without Ctrl: nothing
  CHECK(rig.model().trapezoids.size() == 1);
  key(rig, SoKeyboardEvent::PAD_ADD);
  CHECK(rig.editor->zoom.getValue() == Approx(1.5f));
  key(rig, SoKeyboardEvent::RIGHT_ARROW, true); // Ctrl: scroll (without, the selected part moves)
  CHECK(rig.editor->scroll.getValue() == Approx(0.1f));
  key(rig, SoKeyboardEvent::MINUS);
  CHECK(rig.editor->zoom.getValue() == Approx(1.0f));
}

TEST_CASE("axis labels follow the description's units and the zoom", "[editor][axis]") {
  test::EditorRig rig(test::sampleTransferFunction());
  std::set<std::string> l = labels(rig.editor);
  CHECK(l.count("-1000") == 1);
  CHECK(l.count("3000") == 1);
  CHECK(l.count("HU") == 1);
  CHECK(l.count("zoom 1.0x") == 1);
  rig.params->units = SoTFParams1D::NORMALIZED;
  rig.editor->update();
  l = labels(rig.editor);
  CHECK(l.count("0.5") >= 1);
  CHECK(l.count("normalized") == 1);
  rig.params->units = SoTFParams1D::SCALAR;
  rig.editor->zoom = 21.0f;
  rig.editor->update();
  l = labels(rig.editor);
  CHECK(l.count("scalar") == 1);
  CHECK(l.count("zoom 21.0x") == 1);
  CHECK(l.count("100") == 1); // window 0..195 scalars in steps of 50
  CHECK(l.count("4000") == 0);
}

TEST_CASE("histogram: counts with NaN or negatives and a mismatched range do not break drawing",
          "[editor][badinput][histogram]") {
  test::EditorRig rig(test::sampleTransferFunction());
  const float counts[] = {1.0f, std::nanf(""), -5.0f, 1e9f, 3.0f};
  rig.editor->histogram.setValues(0, 5, counts);
  rig.editor->histogramRange.setValue(100.0f, -100.0f); // empty range: nothing drawn
  rig.editor->logHistogram = TRUE;
  rig.editor->update();
  rig.editor->histogramRange.setValue(-1024.0f, 3072.0f);
  rig.editor->update();
  // Still editable afterwards.
  const float before = rig.model().trapezoids[0].lowerLeft;
  rig.dragPart(0, TrapezoidPart::LowerLeft, SbVec2s(-10, 0));
  CHECK(rig.model().trapezoids[0].lowerLeft < before);
}

// Child process of the next test: geometry is read once per class, at its first instance.
TEST_CASE("broken replacement geometry child", "[.geometry-child]") {
  const std::string dir = test::makeTempDir("broken-geometry");
  writeFileAtomically(dir + "/SoTFScrollBarDragger.iv", "#Inventor V2.1 ascii\nSeparator { Cube { } }\n");
  SoInput::addDirectoryFirst(dir.c_str());
  test::CoinMessages messages;
  auto* thumb = new SoTFScrollBarDragger;
  thumb->ref();
  CHECK(messages.contains("does not DEF every part the dragger needs, using the compiled-in geometry"));
  CHECK(messages.contains("SoTFScrollBarDragger.iv"));
  CHECK(SoNode::getByName("SoTFScrollBarDraggerHandle") != nullptr);
  thumb->unref();
}

TEST_CASE("broken replacement geometry falls back to the compiled-in copy with a warning",
          "[editor][dragger][class][badinput]") {
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  REQUIRE(n > 0);
  self[n] = '\0';
  const std::string run = "\"" + std::string(self) + "\" \"broken replacement geometry child\" > /dev/null 2>&1";
  CHECK(std::system(run.c_str()) == 0);
}
