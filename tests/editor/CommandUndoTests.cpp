// A command applied to the description the editor edits (an SoTFCommand, issue 17) is one undo
// step of the editor: one undo restores the whole TF before it, redo applies it again.
#include "EditorRig.h"

#include <ShapeTF/nodes/SoTFCommand.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SoDB.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoKeyboardEvent.h>
#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoSensorManager.h>

#include <catch2/catch.hpp>

using namespace shapetf;
using shapetf::test::EditorRig;

namespace {

void processSensors() { SoDB::getSensorManager()->processDelayQueue(FALSE); }

TransferFunction namedSample() {
  TransferFunction tf = test::sampleTransferFunction();
  tf.trapezoids[0].tissue = "vessels";
  tf.trapezoids[1].tissue = "bone";
  return tf;
}

void ctrlKey(EditorRig& rig, SoKeyboardEvent::Key k) {
  SoKeyboardEvent e;
  e.setKey(k);
  e.setState(SoButtonEvent::DOWN);
  e.setCtrlDown(TRUE);
  SoHandleEventAction action(rig.viewport);
  action.setEvent(&e);
  action.apply(rig.root);
}

struct CommandRig {
  EditorRig rig{namedSample()};
  SoTFCommand* command = new SoTFCommand;
  CommandRig() {
    command->ref();
    command->params = rig.params;
  }
  ~CommandRig() { command->unref(); }
  CommandRig(const CommandRig&) = delete;
  CommandRig& operator=(const CommandRig&) = delete;
  bool run(const char* text) {
    command->command = text;
    processSensors();
    return command->accepted.getValue() != FALSE;
  }
};

} // namespace

TEST_CASE("a command is one undo step of the editor, undone and redone whole", "[editor][undo][command]") {
  CommandRig c;
  const TransferFunction original = c.rig.model();
  REQUIRE(c.run("sharpen all much")); // rewrites both trapezoids
  const TransferFunction after = c.rig.model();
  REQUIRE(after.trapezoids[0] != original.trapezoids[0]);
  REQUIRE(after.trapezoids[1] != original.trapezoids[1]);
  CHECK(c.rig.editor->getUndoCount() == 1);
  SECTION("through the undo and redo fields") {
    c.rig.editor->undo.touch();
    CHECK(c.rig.model().trapezoids == original.trapezoids);
    CHECK(c.rig.editor->getUndoCount() == 0);
    CHECK(c.rig.editor->getRedoCount() == 1);
    c.rig.editor->redo.touch();
    CHECK(c.rig.model().trapezoids == after.trapezoids);
  }
  SECTION("through Ctrl+Z and Ctrl+Y") {
    ctrlKey(c.rig, SoKeyboardEvent::Z);
    CHECK(c.rig.model().trapezoids == original.trapezoids);
    ctrlKey(c.rig, SoKeyboardEvent::Y);
    CHECK(c.rig.model().trapezoids == after.trapezoids);
  }
  SECTION("the editor's undo itself is not taken for an outside change") {
    c.rig.editor->undo.touch();
    processSensors();
    CHECK(c.rig.editor->getUndoCount() == 0);
    CHECK(c.rig.editor->getRedoCount() == 1);
  }
}

TEST_CASE("commands and editor edits interleave as separate steps", "[editor][undo][command]") {
  CommandRig c;
  const TransferFunction original = c.rig.model();
  REQUIRE(c.run("make the vessels much more opaque"));
  const TransferFunction first = c.rig.model();
  c.rig.editor->selected = 1;
  c.rig.editor->isSimple = TRUE; // an editor edit
  const TransferFunction edited = c.rig.model();
  REQUIRE(c.run("shift the bone down 100 hu"));
  const TransferFunction second = c.rig.model();
  CHECK(c.rig.editor->getUndoCount() == 3);
  c.rig.editor->undo.touch();
  CHECK(c.rig.model().trapezoids == edited.trapezoids);
  c.rig.editor->undo.touch();
  CHECK(c.rig.model().trapezoids == first.trapezoids);
  c.rig.editor->undo.touch();
  CHECK(c.rig.model().trapezoids == original.trapezoids);
  // A new command after undoing drops the redo states, as any new edit does.
  REQUIRE(c.run("hide the bone"));
  CHECK(c.rig.editor->getRedoCount() == 0);
  c.rig.editor->undo.touch();
  CHECK(c.rig.model().trapezoids == original.trapezoids);
  (void)second;
}

TEST_CASE("refused commands and unchanged writes add no undo step", "[editor][undo][command]") {
  CommandRig c;
  const TransferFunction original = c.rig.model();
  CHECK_FALSE(c.run("make the vessels glow"));
  CHECK_FALSE(c.run("make the brain more transparent")); // a tissue this TF lacks
  CHECK(c.rig.editor->getUndoCount() == 0);
  c.rig.params->getTrapezoid(0)->height = original.trapezoids[0].height; // the same value
  processSensors();
  CHECK(c.rig.editor->getUndoCount() == 0);
}

TEST_CASE("an outside change followed at once by an editor edit stays a step of its own", "[editor][undo]") {
  EditorRig rig(namedSample());
  const TransferFunction original = rig.model();
  rig.params->getTrapezoid(0)->height = 0.9f; // a script, before the delay queue runs
  const TransferFunction scripted = rig.model();
  rig.editor->selected = 1;
  rig.editor->isSimple = TRUE;
  CHECK(rig.editor->getUndoCount() == 2);
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids == scripted.trapezoids);
  rig.editor->undo.touch();
  CHECK(rig.model().trapezoids == original.trapezoids);
}
