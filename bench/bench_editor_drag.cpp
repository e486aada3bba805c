// Cost of one drag motion event in SoTransferEditor: SoHandleEventAction with a SoLocation2Event
// on a grabbed plateau dragger (the editor writes the trapezoid and redraws its draggers and
// colourbars), then reading the connected SoLUT1D output (the engine re-samples the 12-bit table).
// No GL: this is the CPU work between two frames of a drag. Reports the median of 5 runs.
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/events/SoMouseButtonEvent.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  ShapeTF::init();
  shapetf::TransferFunction tf;
  for (int i = 0; i < 4; ++i) {
    shapetf::Trapezoid t;
    t.lowerLeft = 0.05f + 0.24f * i;
    t.upperLeft = t.lowerLeft + 0.04f;
    t.upperRight = t.lowerLeft + 0.1f;
    t.lowerRight = t.lowerLeft + 0.14f;
    t.height = 0.6f;
    tf.trapezoids.push_back(t);
  }
  auto* params = new SoTFParams1D;
  params->ref();
  params->setFromModel(tf);
  auto* root = new SoSeparator;
  root->ref();
  auto* editor = new SoTransferEditor;
  editor->params = params;
  root->addChild(editor);
  auto* lut = new SoLUT1D;
  lut->ref();
  lut->params = params;
  auto* sink = new SoGlobalLUT;
  sink->ref();
  sink->positions.connectFrom(&lut->arrayAlpha);
  const SbViewportRegion vp(960, 600);
  auto send = [&](SoEvent& e, SbVec2s at) {
    e.setPosition(at);
    SoHandleEventAction action(vp);
    action.setEvent(&e);
    action.apply(root);
  };
  SbVec3f screen;
  editor->getCamera()->getViewVolume(1.6f).projectToScreen(editor->getPartGrabPoint(1, shapetf::TrapezoidPart::Plateau),
                                                            screen);
  const SbVec2s start(static_cast<short>(std::lround(screen[0] * 960)), static_cast<short>(std::lround(screen[1] * 600)));
  SoMouseButtonEvent press;
  press.setButton(SoMouseButtonEvent::BUTTON1);
  press.setState(SoButtonEvent::DOWN);
  send(press, start);
  const int moves = 400;
  std::vector<double> perEvent;
  float checksum = 0.0f;
  for (int run = 0; run < 5; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < moves; ++i) {
      SoLocation2Event move;
      send(move, SbVec2s(static_cast<short>(start[0] + (i % 40) - 20), static_cast<short>(start[1] + (i % 20) - 10)));
      checksum += sink->positions[1474]; // inside the dragged trapezoid
    }
    const auto t1 = std::chrono::steady_clock::now();
    perEvent.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count() / moves);
  }
  std::sort(perEvent.begin(), perEvent.end());
  std::printf("editor drag motion event incl. 4096-entry SoLUT1D update: median %.3f ms (min %.3f, max %.3f) "
              "over 5 runs of %d moves [checksum %g]\n",
              perEvent[2], perEvent.front(), perEvent.back(), moves, checksum);
  sink->unref();
  lut->unref();
  root->unref();
  params->unref();
  return 0;
}
