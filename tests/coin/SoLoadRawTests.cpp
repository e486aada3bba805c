#include "NodeRef.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Volume.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <numeric>

namespace {

using shapetf::test::Ref;

std::string fieldText(SoField* f) {
  SbString s;
  f->get(s);
  return s.getString();
}

// The "File format / defaults" block of the node's header, as .iv text.
std::string documentedDefaults() {
  const std::string header = shapetf::test::readTextFile(shapetf::test::sourcePath("nodes/SoLoadRaw.h"));
  const auto begin = header.find("\\code\n");
  const auto end = header.find("/// \\endcode");
  REQUIRE(begin != std::string::npos);
  REQUIRE(end != std::string::npos);
  std::string block = header.substr(begin + 6, end - begin - 6), out;
  for (std::size_t pos = 0; pos < block.size();) {
    const auto nl = block.find('\n', pos);
    std::string line = block.substr(pos, nl - pos);
    if (line.rfind("///", 0) == 0) line = line.substr(3);
    out += line + "\n";
    pos = nl == std::string::npos ? block.size() : nl + 1;
  }
  return "#Inventor V2.1 ascii\n" + out;
}

void writeRaw(const std::string& path, const std::vector<std::uint16_t>& values) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * 2));
}

} // namespace

TEST_CASE("SoLoadRaw: defaults match the documented file format block", "[SoLoadRaw]") {
  SoLoadRaw* fresh = new SoLoadRaw;
  Ref keep(fresh);
  std::string error;
  SoSeparator* root = ShapeTF::readIvString(documentedDefaults(), "SoLoadRaw.h", &error);
  REQUIRE(root);
  Ref keepRoot(root);
  auto* doc = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(root, SoLoadRaw::getClassTypeId()));
  REQUIRE(doc);
  SoFieldList fields;
  REQUIRE(fresh->getFields(fields) == 27);
  for (int i = 0; i < fields.getLength(); ++i) {
    SbName name;
    fresh->getFieldName(fields[i], name);
    INFO("field " << name.getString());
    CHECK(fieldText(fields[i]) == fieldText(doc->getField(name)));
  }
  CHECK(fresh->getVolume() != nullptr); // the phantom is the default
  CHECK(fresh->status.getValue() == "PHANTOM");
}

TEST_CASE("SoLoadRaw: histogram output counts every voxel in histogramBins bins", "[SoLoadRaw]") {
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->phantomSize = 24;
  const auto v = n->getVolume();
  REQUIRE(n->histogram.getNum() == 256);
  const float* c = n->histogram.getValues(0);
  CHECK(std::accumulate(c, c + 256, 0.0) == double(v->voxelCount()));
  CHECK(n->histogramRange.getValue() == n->dataRange.getValue());
  // Air (-1000 HU, the minimum) fills the first bin.
  CHECK(c[0] > 0.4f * v->voxelCount());
  n->histogramBins = 16;
  n->update();
  CHECK(n->histogram.getNum() == 16);
  CHECK(n->getRevision() == 1); // a new bin count does not reload
  shapetf::test::CoinMessages messages;
  n->histogramBins = 0;
  n->update();
  CHECK(n->histogram.getNum() == 16);
  CHECK(messages.contains("histogramBins"));
}

TEST_CASE("SoLoadRaw: loads a RAW file lazily, with the raw fields", "[SoLoadRaw]") {
  const std::string dir = shapetf::test::makeTempDir("soloadraw-raw");
  std::vector<std::uint16_t> values(4 * 3 * 2);
  std::iota(values.begin(), values.end(), std::uint16_t(100));
  writeRaw(dir + "/v.raw", values);
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->fileName = (dir + "/v.raw").c_str();
  n->dimensions.setValue(4, 3, 2);
  n->spacing.setValue(0.5f, 0.5f, 2.0f);
  n->rescaleIntercept = -50.0f;
  CHECK(n->getRevision() == 0); // nothing loaded until it is needed
  const auto v = n->getVolume();
  REQUIRE(v);
  CHECK(n->status.getValue() == "LOADED");
  CHECK(v->valueAt(3, 2, 1) == 123.0f - 50.0f);
  CHECK(n->dataRange.getValue() == SbVec2f(50.0f, 73.0f));
  CHECK(n->loadedSpacing.getValue() == SbVec3f(0.5f, 0.5f, 2.0f));
  SbVec3f hi;
  n->modelMatrix.getValue().multVecMatrix(SbVec3f(1, 1, 1), hi);
  CHECK(hi == SbVec3f(1.0f, 0.75f, 2.0f));
}

TEST_CASE("SoLoadRaw: a failed load keeps the previous volume and says why", "[SoLoadRaw][errors]") {
  const std::string dir = shapetf::test::makeTempDir("soloadraw-fail");
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->phantomSize = 16;
  const auto before = n->getVolume();
  REQUIRE(before);
  const SbVec2f range = n->dataRange.getValue();
  shapetf::test::CoinMessages messages;
  SECTION("missing file") {
    n->fileName = (dir + "/missing.raw").c_str();
    n->dimensions.setValue(2, 2, 2);
    CHECK(n->getVolume() == before);
    CHECK(n->status.getValue() == "FAILED");
    CHECK(std::string(n->errorMessage.getValue().getString()).find("missing.raw") != std::string::npos);
    CHECK(messages.contains("SoLoadRaw"));
    CHECK(messages.contains("missing.raw"));
  }
  SECTION("truncated file") {
    writeRaw(dir + "/short.raw", std::vector<std::uint16_t>(7, 1));
    n->fileName = (dir + "/short.raw").c_str();
    n->dimensions.setValue(2, 2, 2);
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("truncated"));
  }
  SECTION("NaN spacing") {
    writeRaw(dir + "/ok.raw", std::vector<std::uint16_t>(8, 1));
    n->fileName = (dir + "/ok.raw").c_str();
    n->dimensions.setValue(2, 2, 2);
    n->spacing.setValue(1.0f, std::nanf(""), 1.0f);
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("spacing y"));
  }
  SECTION("cancelled through the progress callback") {
    writeRaw(dir + "/ok.raw", std::vector<std::uint16_t>(8, 1));
    n->fileName = (dir + "/ok.raw").c_str();
    n->dimensions.setValue(2, 2, 2);
    n->setProgressCallback([](float) { return false; });
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("cancelled"));
  }
  SECTION("phantom size out of range") {
    n->phantomSize = 4;
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("size 4"));
  }
  SECTION("phantom point spread out of range or NaN") {
    n->phantomPointSpread = 4.5f;
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("phantomPointSpread 4.5"));
    CHECK(std::string(n->errorMessage.getValue().getString()).find("phantomPointSpread") != std::string::npos);
  }
  SECTION("phantom point spread NaN") {
    n->phantomPointSpread = std::nanf("");
    CHECK(n->getVolume() == before);
    CHECK(messages.contains("phantomPointSpread nan"));
  }
  CHECK(n->getRevision() == 1);
  CHECK(n->dataRange.getValue() == range);
  CHECK(n->loadedDimensions.getValue() == SbVec3i32(16, 16, 16));
}

TEST_CASE("SoLoadRaw: .iv round trip keeps enum names and writes no outputs", "[SoLoadRaw]") {
  auto* root = new SoSeparator;
  Ref keep(root);
  auto* n = new SoLoadRaw;
  root->addChild(n);
  n->fileName = "/data/ct.raw";
  n->format = SoLoadRaw::RAW;
  n->voxelType = SoLoadRaw::FLOAT;
  n->byteOrder = SoLoadRaw::BIG;
  n->dimensions.setValue(10, 20, 30);
  n->headerSize = 12;
  n->phantomSize = 16;
  auto* loaded = new SoLoadRaw;
  loaded->phantomSize = 16;
  root->addChild(loaded);
  REQUIRE(loaded->getVolume());
  REQUIRE(loaded->histogram.getNum() == 256);
  {
    shapetf::test::CoinMessages quiet;
    n->update(); // fails: the file does not exist; the outputs say so but are not written
    REQUIRE(n->status.getValue() == "FAILED");
  }
  const std::string text = ShapeTF::writeIvString(root);
  INFO(text);
  CHECK(text.find("format RAW") != std::string::npos);
  CHECK(text.find("voxelType FLOAT") != std::string::npos);
  CHECK(text.find("byteOrder BIG") != std::string::npos);
  CHECK(text.find("histogram [") == std::string::npos);
  CHECK(text.find("dataRange ") == std::string::npos);
  CHECK(text.find("status \"") == std::string::npos);
  std::string error;
  SoSeparator* again = ShapeTF::readIvString(text, "roundtrip.iv", &error);
  REQUIRE(again);
  Ref keepAgain(again);
  auto* m = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(again, SoLoadRaw::getClassTypeId()));
  REQUIRE(m);
  CHECK(m->format.getValue() == SoLoadRaw::RAW);
  CHECK(m->voxelType.getValue() == SoLoadRaw::FLOAT);
  CHECK(m->byteOrder.getValue() == SoLoadRaw::BIG);
  CHECK(m->dimensions.getValue() == SbVec3i32(10, 20, 30));
  CHECK(m->headerSize.getValue() == 12);
  CHECK(ShapeTF::readIvString("#Inventor V2.1 ascii\nSoLoadRaw { voxelType DOUBLE }", "bad.iv", &error) == nullptr);
  CHECK(error.find("bad.iv") != std::string::npos);
}

TEST_CASE("SoLoadRaw: traversals put the volume into SoLoadedVolumeElement", "[SoLoadRaw]") {
  auto* root = new SoSeparator;
  Ref keep(root);
  auto* inner = new SoSeparator;
  auto* n = new SoLoadRaw;
  n->phantomSize = 16;
  auto* probeInside = new SoCallback;
  auto* probeOutside = new SoCallback;
  inner->addChild(n);
  inner->addChild(probeInside);
  root->addChild(inner);
  root->addChild(probeOutside);
  struct Seen {
    std::shared_ptr<const shapetf::Volume> volume;
    std::uint64_t revision = 99;
    int calls = 0;
  } inside, outside;
  const auto probe = [](void* data, SoAction* action) {
    if (!action->getState()) return;
    auto* s = static_cast<Seen*>(data);
    s->volume = SoLoadedVolumeElement::getVolume(action->getState());
    s->revision = SoLoadedVolumeElement::getRevision(action->getState());
    ++s->calls;
  };
  probeInside->setCallback(probe, &inside);
  probeOutside->setCallback(probe, &outside);
  SoCallbackAction cb;
  cb.apply(root);
  REQUIRE(inside.calls > 0);
  CHECK(inside.volume == n->getVolume());
  CHECK(inside.volume->dims[0] == 16);
  CHECK(inside.revision == 1);
  CHECK(outside.volume == nullptr); // the separator pops it
  CHECK(outside.revision == 0);
  n->phantomSize = 20;
  SoGetBoundingBoxAction bbox(SbViewportRegion(64, 64));
  bbox.apply(root);
  CHECK(inside.volume->dims[0] == 20);
  CHECK(inside.revision == 2);
  CHECK(inside.volume.use_count() >= 2); // shared with the node, not copied
}

TEST_CASE("SoLoadRaw: a relative fileName is found beside the .iv file", "[SoLoadRaw]") {
  const std::string dir = shapetf::test::makeTempDir("soloadraw-relative");
  writeRaw(dir + "/v.raw", std::vector<std::uint16_t>(8, 42));
  {
    std::ofstream iv(dir + "/scene.iv");
    iv << "#Inventor V2.1 ascii\nSoLoadRaw { fileName \"v.raw\" dimensions 2 2 2 }\n";
  }
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/scene.iv", &error);
  REQUIRE(root);
  Ref keep(root);
  auto* n = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(root, SoLoadRaw::getClassTypeId()));
  REQUIRE(n);
  const auto v = n->getVolume();
  REQUIRE(v);
  CHECK(n->status.getValue() == "LOADED");
  CHECK(v->valueAt(1, 1, 1) == 42.0f);
}

TEST_CASE("SoLoadRaw: a copy of a network read from another folder still finds its relative file", "[SoLoadRaw]") {
  const std::string dir = shapetf::test::makeTempDir("soloadraw-copy");
  writeRaw(dir + "/v.raw", std::vector<std::uint16_t>(8, 43));
  {
    std::ofstream iv(dir + "/scene.iv");
    iv << "#Inventor V2.1 ascii\nSeparator { SoLoadRaw { fileName \"v.raw\" dimensions 2 2 2 } }\n";
  }
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/scene.iv", &error);
  REQUIRE(root);
  Ref keep(root);
  auto* copy = static_cast<SoSeparator*>(root->copy());
  Ref keepCopy(copy);
  auto* n = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(copy, SoLoadRaw::getClassTypeId()));
  REQUIRE(n);
  CHECK(n != ShapeTF::findFirstNode(root, SoLoadRaw::getClassTypeId()));
  // A traversal of the copy loads the file: the bounding box action reaches the node.
  SoGetBoundingBoxAction bbox(SbViewportRegion(64, 64));
  bbox.apply(copy);
  INFO(n->errorMessage.getValue().getString());
  CHECK(n->status.getValue() == "LOADED");
  const auto v = n->getVolume();
  REQUIRE(v);
  CHECK(v->valueAt(1, 1, 1) == 43.0f);
}
