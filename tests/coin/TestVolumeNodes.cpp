// SoLut and SoVolumeSlicer without GL: defaults, .iv round trips, warnings, bounding box.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/SoDB.h>
#include <Inventor/SoInput.h>
#include <Inventor/SoOutput.h>
#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <memory>
#include <string>

namespace {

SoNode* readNode(const std::string& text) {
  SoInput in;
  in.setBuffer(text.data(), text.size());
  SoSeparator* root = SoDB::readAll(&in);
  REQUIRE(root != nullptr);
  root->ref();
  SoNode* node = root->getChild(0);
  node->ref();
  root->unref();
  node->unrefNoDelete();
  return node;
}

std::string writeNode(SoNode* node) { return ShapeTF::writeIvString(node); }

} // namespace

TEST_CASE("SoLut defaults match its documentation", "[lut]") {
  SoLut* lut = new SoLut;
  lut->ref();
  CHECK(lut->inputMode.getValue() == SoLut::ARRAY);
  CHECK(lut->arrayColor.getNum() == 0);
  CHECK(lut->arrayAlpha.getNum() == 0);
  CHECK(lut->bitsUsed.getValue() == 12);
  CHECK(lut->dataRange.getValue() == SbVec2f(-1024, 3072));
  CHECK(lut->getTable() == nullptr);
  lut->unref();
}

TEST_CASE("SoLut builds its table from the arrays and changes revision only on change", "[lut]") {
  auto* lut = static_cast<SoLut*>(readNode("#Inventor V2.1 ascii\nSoLut { arrayColor [1 0 0, 0 1 0] arrayAlpha [0 0.5] bitsUsed 1 dataRange 0 2 }"));
  lut->ref();
  const auto table = lut->getTable();
  REQUIRE(table);
  CHECK(table->size() == 2);
  CHECK(table->rgba[5] == 1.0f);
  CHECK(table->rgba[7] == 0.5f);
  CHECK(table->dataMax == 2.0f);
  const auto revision = lut->getRevision();
  CHECK(lut->getRevision() == revision);
  lut->arrayAlpha.set1Value(0, 0.25f);
  CHECK(lut->getRevision() != revision);
  CHECK(lut->getTable()->rgba[3] == 0.25f);
  lut->unref();
}

TEST_CASE("SoLut warns about mismatched counts, NaN alpha and a bad data range", "[lut]") {
  shapetf::test::CoinMessages messages;
  SoLut* lut = new SoLut;
  lut->ref();
  lut->arrayColor.setNum(3);
  lut->arrayAlpha.setValues(0, 2, std::array<float, 2>{{NAN, 0.5f}}.data());
  const auto table = lut->getTable();
  REQUIRE(table);
  CHECK(table->size() == 2);
  CHECK(table->rgba[3] == 0.0f);
  CHECK(messages.contains("arrayColor has 3 entries but arrayAlpha 2"));
  CHECK(messages.contains("NaN"));
  CHECK(messages.contains("not 2^bitsUsed = 4096"));
  lut->dataRange.setValue(5, 5);
  CHECK(lut->getTable() == nullptr);
  CHECK(messages.contains("dataRange"));
  lut->unref();
}

TEST_CASE("SoVolumeSlicer defaults and enum names survive an .iv round trip", "[slicer]") {
  SoVolumeSlicer* s = new SoVolumeSlicer;
  s->ref();
  CHECK(s->compositing.getValue() == SoVolumeSlicer::ALPHA);
  CHECK(s->textureMode.getValue() == SoVolumeSlicer::TEXTURE_3D);
  CHECK(s->numSlices.getValue() == 0);
  CHECK(s->interacting.getValue() == FALSE);
  CHECK(s->interactiveSlices.getValue() == 64);
  CHECK(s->shading.getValue() == FALSE);
  CHECK(s->skipEmptySpace.getValue() == TRUE);
  CHECK(s->brickSize.getValue() == 16);
  CHECK(s->maxBrickMegabytes.getValue() == 512.0f);
  s->compositing = SoVolumeSlicer::MIP;
  s->textureMode = SoVolumeSlicer::TEXTURE_2D;
  const std::string text = writeNode(s);
  CHECK(text.find("compositing MIP") != std::string::npos);
  CHECK(text.find("textureMode TEXTURE_2D") != std::string::npos);
  auto* back = static_cast<SoVolumeSlicer*>(readNode("#Inventor V2.1 ascii\n" + text.substr(text.find('\n') + 1)));
  back->ref();
  CHECK(back->compositing.getValue() == SoVolumeSlicer::MIP);
  CHECK(back->textureMode.getValue() == SoVolumeSlicer::TEXTURE_2D);
  back->unref();
  s->unref();
}

namespace {
struct VolumeHolder {
  std::shared_ptr<const shapetf::Volume> volume;
};
void setVolume(void* data, SoAction* action) {
  if (!action->isOfType(SoGetBoundingBoxAction::getClassTypeId())) return;
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), static_cast<VolumeHolder*>(data)->volume, 1);
}
} // namespace

TEST_CASE("SoVolumeSlicer's bounding box is dims times spacing around the origin", "[slicer]") {
  VolumeHolder holder{std::make_shared<const shapetf::Volume>(shapetf::makeHeadPhantom(16))};
  auto* root = new SoSeparator;
  root->ref();
  auto* source = new SoCallback;
  source->setCallback(setVolume, &holder);
  root->addChild(source);
  root->addChild(new SoVolumeSlicer);
  SoGetBoundingBoxAction bbox(SbViewportRegion(100, 100));
  bbox.apply(root);
  const SbBox3f box = bbox.getBoundingBox();
  CHECK(box.getMin()[0] == Approx(-125.0f));
  CHECK(box.getMax()[2] == Approx(125.0f));
  root->removeChild(source);
  bbox.apply(root);
  CHECK(bbox.getBoundingBox().isEmpty());
  root->unref();
}

TEST_CASE("SoLut connected from SoLUT1D as in thesis Figure 4.4 holds the sampled LUT", "[lut]") {
  const std::string text = "#Inventor V2.1 ascii\n"
                           "Separator {\n"
                           "  DEF TF SoTFParams1D {\n"
                           "    trapezoids [ SoTrapezoid { lowerLeft 0.2 upperLeft 0.3 upperRight 0.4 lowerRight 0.5\n"
                           "                               height 0.8 isSimple FALSE colors [ 1 0 0, 1 0 0, 1 0 0, 1 0 0, 1 0 0, 1 0 0 ] } ]\n"
                           "    bitsUsed 8 dataRange 0 256\n"
                           "  }\n"
                           "  SoLut {\n"
                           "    arrayColor = DEF ENGINE SoLUT1D { params USE TF bitsUsed = USE TF.bitsUsed } . arrayColor\n"
                           "    arrayAlpha = USE ENGINE.arrayAlpha\n"
                           "    bitsUsed = USE TF.bitsUsed\n"
                           "    dataRange = USE TF.dataRange\n"
                           "  }\n"
                           "}\n";
  SoInput in;
  in.setBuffer(text.data(), text.size());
  SoSeparator* root = SoDB::readAll(&in);
  REQUIRE(root);
  root->ref();
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  auto* lut = static_cast<SoLut*>(ShapeTF::findFirstNode(root, SoLut::getClassTypeId()));
  REQUIRE(params);
  REQUIRE(lut);
  const shapetf::Lut expected = shapetf::sampleLut(params->toModel());
  auto table = lut->getTable();
  REQUIRE(table);
  REQUIRE(table->size() == 256);
  CHECK(table->dataMax == 256.0f);
  for (int i = 0; i < 256; ++i) {
    CHECK(table->rgba[4 * static_cast<std::size_t>(i) + 3] == Approx(expected.alpha[static_cast<std::size_t>(i)]));
    CHECK(table->rgba[4 * static_cast<std::size_t>(i)] == Approx(expected.colors[static_cast<std::size_t>(i)].r));
  }
  // An edit of the description reaches the renderer's table through the connections.
  const auto revision = lut->getRevision();
  static_cast<SoTrapezoid*>(params->getTrapezoid(0))->height = 0.4f;
  CHECK(lut->getRevision() != revision);
  CHECK(lut->getTable()->rgba[4 * 89 + 3] == Approx(0.4f));
  root->unref();
}
