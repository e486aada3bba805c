// Soak (hardening): 100,000 random edits on one description through the editor (drags, command
// fields, undo/redo, zoom, scroll), the PCA slider and direct parameter writes. After every edit
// every restriction holds; every 50 edits the connected SoLUT1D equals sampleLut of the
// description; resident memory stays flat between edit 2,000 and the end.
#include <catch2/catch.hpp>

#include "EditorRig.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <unistd.h>

using shapetf::TrapezoidPart;

namespace {

long residentKilobytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

shapetf::TransferFunction cta(int i) {
  std::string error;
  SoTFParams1D* p = shapetf::test::loadTransferFunction(shapetf::test::ctaPath(i), &error);
  INFO(error);
  REQUIRE(p);
  const shapetf::TransferFunction tf = p->toModel();
  p->unref();
  return tf;
}

// An SoPCA trained on the twelve CTA TFs, then attached to `params`.
SoPCA* trainedPca(SoTFParams1D* params) {
  SoPCA* pca = new SoPCA;
  pca->ref();
  SoTFParams1D* scratch = new SoTFParams1D;
  scratch->ref();
  pca->params.setValue(scratch);
  for (int i = 1; i <= 12; ++i) {
    scratch->setFromModel(cta(i));
    pca->save.touch();
  }
  pca->params.setValue(params);
  scratch->unref();
  return pca;
}

} // namespace

TEST_CASE("soak: 100,000 random edits keep every restriction, the LUT in step and memory flat", "[soak]") {
  // Refused commands (undo with nothing to undo, ...) warn; collect the warnings instead of
  // printing a hundred thousand lines.
  shapetf::test::CoinMessages messages;
  shapetf::test::EditorRig rig(cta(1));
  SoPCA* pca = trainedPca(rig.params);
  REQUIRE(pca->numEigenvectors.getValue() == 1);
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  std::uniform_int_distribution<int> pixels(-40, 40);
  const int kEdits = 100000;
  long rssAfterWarmUp = 0;
  int drags = 0, sliderMoves = 0, commands = 0, direct = 0;
  for (int edit = 0; edit < kEdits; ++edit) {
    const int kind = static_cast<int>(unit(rng) * 100);
    const int count = rig.params->getNumTrapezoids();
    if (kind < 40) {
      pca->sliders.set1Value(0, unit(rng));
      ++sliderMoves;
    } else if (kind < 45 && count > 0) {
      const int t = static_cast<int>(unit(rng) * count) % count;
      const auto part = static_cast<TrapezoidPart>(static_cast<int>(unit(rng) * shapetf::kTrapezoidPartCount) %
                                                   shapetf::kTrapezoidPartCount);
      rig.dragPart(t, part, SbVec2s(static_cast<short>(pixels(rng)), static_cast<short>(pixels(rng))), 2);
      ++drags;
    } else if (kind < 75) {
      // Direct writes of a valid TF, as a script or another node would make them.
      std::vector<float> v = rig.params->getParameterVector();
      for (size_t k = 0; k + 4 < v.size(); k += 5) {
        float e[4] = {unit(rng), unit(rng), unit(rng), unit(rng)};
        std::sort(e, e + 4);
        const bool ramp = rig.params->getTrapezoid(static_cast<int>(k / 5))->isSimple.getValue();
        v[k] = e[0];
        v[k + 1] = ramp ? 1.0f : e[3];
        v[k + 2] = e[1];
        v[k + 3] = ramp ? 1.0f : e[2];
        v[k + 4] = unit(rng);
      }
      std::string error;
      REQUIRE(rig.params->setParameterVector(v, &error));
      ++direct;
    } else {
      const int command = static_cast<int>(unit(rng) * 8);
      switch (command) {
      case 0: rig.editor->undo.touch(); break;
      case 1: rig.editor->redo.touch(); break;
      case 2: rig.editor->zoom = 1.0f + 20.0f * unit(rng); break;
      case 3: rig.editor->scroll = unit(rng); break;
      case 4: rig.editor->selected = count > 0 ? static_cast<int>(unit(rng) * count) % count : 0; break;
      case 5: rig.editor->active = unit(rng) < 0.8f; break;
      case 6: rig.editor->useGlobalColors = unit(rng) < 0.5f; break;
      default:
        // While a third trapezoid is there, the PCA's parameter count does not fit: a slider move
        // must be refused cleanly, and the description stays as it is.
        rig.editor->addTrapezoid.touch();
        pca->sliders.set1Value(0, unit(rng));
        break;
      }
      // Undo and redo can bring trapezoids back: keep the list at two, so that most slider moves
      // fit the model's ten parameters.
      while (rig.params->getNumTrapezoids() > 2) {
        rig.editor->selected = rig.params->getNumTrapezoids() - 1;
        rig.editor->removeSelected.touch();
      }
      ++commands;
    }
    const shapetf::TransferFunction tf = rig.params->toModel();
    for (size_t t = 0; t < tf.trapezoids.size(); ++t) {
      const auto violations = shapetf::checkTrapezoid(tf.trapezoids[t]);
      if (!violations.empty()) {
        FAIL("edit " << edit << " kind " << kind << ": trapezoid " << t << " "
                     << shapetf::describeViolations(violations));
      }
    }
    if (edit % 50 == 0) {
      const shapetf::Lut expected = shapetf::sampleLut(tf);
      REQUIRE(rig.lutSink->positions.getNum() == expected.size());
      for (int i = 0; i < expected.size(); i += 7) {
        if (rig.lutSink->positions[i] != expected.alpha[i]) FAIL("edit " << edit << ": LUT entry " << i << " out of step");
      }
    }
    if (edit == 2000) rssAfterWarmUp = residentKilobytes();
    if (edit % 1000 == 0) messages.clear();
  }
  const long growth = residentKilobytes() - rssAfterWarmUp;
  std::printf("soak: %d drags, %d slider moves, %d direct writes, %d commands; resident %+ld kB\n", drags,
              sliderMoves, direct, commands, growth);
  CHECK(drags > 4000);
  CHECK(sliderMoves > 35000);
  CHECK(growth < 8 * 1024);
  pca->unref();
}
