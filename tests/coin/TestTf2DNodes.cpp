// SoLut with a 2D table (gradientEntries, gradientRange) and SoGradientVolume, without GL.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/nodes/SoGradientVolume.h>
#include <ShapeTF/nodes/SoLut.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <numeric>

namespace {

void fill(SoLut* lut, int entries) {
  lut->arrayColor.setNum(entries);
  lut->arrayAlpha.setNum(entries);
  for (int i = 0; i < entries; ++i) {
    lut->arrayColor.set1Value(i, SbColor(1.0f, 0.0f, 0.0f));
    lut->arrayAlpha.set1Value(i, (i % 7) / 7.0f);
  }
}

} // namespace

TEST_CASE("SoLut 2D fields: defaults as documented, a 1D table unchanged", "[lut][tf2d]") {
  SoLut* lut = new SoLut;
  lut->ref();
  CHECK(lut->gradientEntries.getValue() == 1);
  CHECK(lut->gradientRange.getValue() == SbVec2f(0.0f, 1000.0f));
  lut->bitsUsed = 4;
  fill(lut, 16);
  REQUIRE(lut->getTable());
  CHECK(lut->getTable()->size() == 16);
  CHECK_FALSE(lut->getTable()->gradientTable);
  lut->unref();
}

TEST_CASE("SoLut with gradientEntries M holds the 2D table and its value envelope", "[lut][tf2d]") {
  SoLut* lut = new SoLut;
  lut->ref();
  shapetf::test::CoinMessages messages;
  lut->bitsUsed = 4;
  lut->gradientEntries = 8;
  lut->gradientRange.setValue(0.0f, 400.0f);
  fill(lut, 16 * 8);
  const auto table = lut->getTable();
  REQUIRE(table);
  REQUIRE(table->gradientTable);
  CHECK(table->gradientTable->valueEntries == 16);
  CHECK(table->gradientTable->gradientEntries == 8);
  CHECK(table->gradientTable->gradientMax == 400.0f);
  CHECK(table->size() == 16); // the envelope
  CHECK(messages.all().empty());
  const auto revision = lut->getRevision();
  lut->gradientRange.setValue(0.0f, 500.0f);
  CHECK(lut->getRevision() != revision);

  // A multiple of M that is not 2^bitsUsed * M: used, with a warning naming both numbers.
  fill(lut, 32 * 8);
  REQUIRE(lut->getTable());
  CHECK(lut->getTable()->gradientTable->valueEntries == 32);
  CHECK(messages.contains("256 entries, not 2^bitsUsed * gradientEntries = 128"));
  // No multiple of M: no table.
  messages.clear();
  fill(lut, 16 * 8 + 3);
  CHECK_FALSE(lut->getTable());
  CHECK(messages.contains("131 entries, no multiple of gradientEntries 8"));
  // An empty or reversed gradientRange: no 2D table, the envelope stays.
  messages.clear();
  fill(lut, 16 * 8);
  lut->gradientRange.setValue(300.0f, 300.0f);
  REQUIRE(lut->getTable());
  CHECK_FALSE(lut->getTable()->gradientTable);
  CHECK(lut->getTable()->size() == 16);
  CHECK(messages.contains("gradientRange 300.000000 300.000000 is not a finite range"));
  lut->gradientRange.setValue(0.0f, 400.0f);
  lut->gradientEntries = 0;
  messages.clear();
  REQUIRE(lut->getTable());
  CHECK(messages.contains("gradientEntries 0 is outside [1, 4096]"));
  lut->unref();
}

namespace {

struct Source {
  std::shared_ptr<const shapetf::Volume> volume;
  std::uint64_t revision = 1;
};

void setVolume(void* data, SoAction* action) {
  auto* s = static_cast<Source*>(data);
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), s->volume, s->revision);
}

} // namespace

TEST_CASE("SoGradientVolume computes the gradient once per volume and publishes its histograms", "[tf2d]") {
  Source source;
  source.volume = std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(20));
  SoSeparator* root = new SoSeparator;
  root->ref();
  auto* cb = new SoCallback;
  cb->setCallback(setVolume, &source);
  root->addChild(cb);
  auto* node = new SoGradientVolume;
  root->addChild(node);
  CHECK(node->histogramBins.getValue() == 256);
  CHECK(node->jointValueBins.getValue() == 256);
  CHECK(node->jointGradientBins.getValue() == 128);
  CHECK(node->jointSize.getValue() == SbVec2i32(0, 0));
  SoCallbackAction action;
  action.apply(root);
  const auto gradient = node->getGradient();
  REQUIRE(gradient);
  CHECK(node->gradientUnit.getValue() == "HU/mm");
  CHECK(node->magnitudeRange.getValue()[1] == Approx(gradient->maxValue));
  CHECK(node->histogram.getNum() == 256);
  const float voxels = static_cast<float>(source.volume->voxelCount());
  CHECK(std::accumulate(node->histogram.getValues(0), node->histogram.getValues(0) + 256, 0.0f) == voxels);
  CHECK(node->jointHistogram.getNum() == 256 * 128);
  CHECK(node->jointSize.getValue() == SbVec2i32(256, 128));
  CHECK(std::accumulate(node->jointHistogram.getValues(0), node->jointHistogram.getValues(0) + 256 * 128, 0.0f) == voxels);
  CHECK(node->jointHistogram.isDefault());
  // The same volume again: no recomputation. A bin change: only the histograms.
  action.apply(root);
  CHECK(node->getGradient() == gradient);
  node->jointGradientBins = 16;
  action.apply(root);
  CHECK(node->getGradient() == gradient);
  CHECK(node->jointHistogram.getNum() == 256 * 16);
  // A bad bin count keeps the previous histogram, with a warning naming it.
  shapetf::test::CoinMessages messages;
  node->jointGradientBins = 0;
  action.apply(root);
  CHECK(node->jointHistogram.getNum() == 256 * 16);
  CHECK(messages.contains("jointGradientBins 0"));
  // A new revision recomputes.
  source.revision = 2;
  action.apply(root);
  CHECK(node->getGradient() != gradient);
  root->unref();
}
