// Testing a dragger with synthesized events (docs/getting-started.md): a Coin SoTranslate1Dragger
// dragged 64 pixels to the right moves by 64 / 512 of the 4-unit view, 0.5 units. Built and run
// against the installed ShapeTF by the install test (tests/consumer).
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/testing/EventRig.h>

#include <Inventor/draggers/SoTranslate1Dragger.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdio>

int main() {
  ShapeTF::init(); // Coin, its draggers and ShapeTF's nodes
  SoSeparator* root = new SoSeparator;
  SoOrthographicCamera* camera = new SoOrthographicCamera;
  camera->height = 4.0f; // the view is 4 units high (and wide, in a square viewport)
  camera->position = SbVec3f(0, 0, 5);
  root->addChild(camera);
  SoTranslate1Dragger* dragger = new SoTranslate1Dragger;
  root->addChild(dragger);

  shapetf::EventRig rig(root, SbViewportRegion(512, 512));
  const SbVec2s at = rig.toPixel(SbVec3f(0, 0, 0)); // on the dragger's geometry
  const bool grabbed = rig.drag(at, SbVec2s(64, 0));
  const float x = dragger->translation.getValue()[0];
  std::printf("grabbed %d translation %.3f\n", grabbed ? 1 : 0, x);
  return grabbed && std::fabs(x - 0.5f) < 1e-3f ? 0 : 1;
}
