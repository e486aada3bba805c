// Not a test: `scripts/make-editor-image.sh` runs this hidden case to make the documentation's
// editor screenshots (docs/images/editor-{small,medium,large}.png): iv/tf/cta_01.iv with a third,
// switched-off trapezoid, a CT-like histogram, the vessel trapezoid selected, the pointer over the
// bone ramp (so the read-out shows), rendered offscreen (EGL) at 640x320, 1200x600 and 1920x1080.
#include "EditorRig.h"

#include <support/TestSupport.h>

#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/actions/SoHandleEventAction.h>
#include <Inventor/events/SoLocation2Event.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace shapetf;

TEST_CASE("editor screenshots for the documentation", "[.editor-images]") {
  const char* dir = std::getenv("SHAPETF_EDITOR_IMAGES");
  REQUIRE(dir);
  std::string error;
  SoSeparator* file = ShapeTF::readIvFile(test::sourcePath("iv/tf/cta_01.iv"), &error);
  REQUIRE(file);
  file->ref();
  auto* loaded = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(file, SoTFParams1D::getClassTypeId()));
  REQUIRE(loaded);
  TransferFunction tf = loaded->toModel();
  file->unref();
  Trapezoid lung; // switched off: grey, dashed, lightly filled
  lung.lowerLeft = tf.toPosition(-950);
  lung.upperLeft = tf.toPosition(-870);
  lung.upperRight = tf.toPosition(-700);
  lung.lowerRight = tf.toPosition(-560);
  lung.height = 0.3f;
  lung.active = false;
  tf.trapezoids.push_back(lung);
  tf.globalColors.positions = {0.0f, 0.3f, 0.6f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {0.6f, 0.1f, 0.05f}, {1.0f, 0.6f, 0.1f}, {1, 1, 1}};
  std::vector<float> histogram(256);
  for (int i = 0; i < 256; ++i) {
    const double hu = -1024 + 16 * (i + 0.5);
    histogram[i] = static_cast<float>(9000 * std::exp(-std::pow((hu + 1000) / 40, 2)) +
                                      5000 * std::exp(-std::pow((hu - 40) / 60, 2)) +
                                      1800 * std::exp(-std::pow((hu + 90) / 40, 2)) +
                                      300 * std::exp(-(hu - 200) / 500.0) * (hu > 200) + 40);
  }
  const int sizes[3][2] = {{640, 320}, {1200, 600}, {1920, 1080}};
  const char* names[3] = {"small", "medium", "large"};
  for (int s = 0; s < 3; ++s) {
    const int w = sizes[s][0], h = sizes[s][1];
    test::EditorRig rig(tf);
    rig.viewport = SbViewportRegion(static_cast<short>(w), static_cast<short>(h));
    rig.editor->histogram.setValues(0, 256, histogram.data());
    rig.editor->histogramRange.setValue(-1024, 3072);
    rig.editor->logHistogram = TRUE;
    rig.editor->selected = 1;
    rig.editor->selectedPart = SoTransferEditor::UPPER_RIGHT;
    SoLocation2Event move;
    move.setPosition(SbVec2s(0, 0));
    SoHandleEventAction first(rig.viewport); // the editor fits itself to the viewport
    first.setEvent(&move);
    first.apply(rig.root);
    SbVec3f screen;
    rig.editor->getCamera()->getViewVolume(float(w) / h).projectToScreen(SbVec3f(tf.toPosition(1400), 0.3f, 0), screen);
    move.setPosition(SbVec2s(static_cast<short>(screen[0] * w), static_cast<short>(screen[1] * h)));
    SoHandleEventAction over(rig.viewport);
    over.setEvent(&move);
    over.apply(rig.root);
    ShapeTF::OffscreenImageRenderer renderer(w, h);
    renderer.setBackground(0.09f, 0.1f, 0.12f);
    const std::vector<std::uint8_t> image = renderer.render(rig.root);
    REQUIRE(image.size() == std::size_t(w) * h * 3);
    writePng(std::string(dir) + "/editor-" + names[s] + ".png", w, h, 3, image, true);
  }
}
