#include "support/TestSupport.h"

#include <cmath>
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

struct Ref {
  explicit Ref(SoNode* n) : node(n) { node->ref(); }
  ~Ref() { node->unref(); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  SoNode* node;
};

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

TEST_CASE("SoLoadRaw: the default phantom and its outputs", "[SoLoadRaw]") {
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->phantomSize = 32;
  const auto v = n->getVolume();
  REQUIRE(v);
  CHECK(v->dims == std::array<int, 3>{{32, 32, 32}});
  CHECK(n->getRevision() == 1);
  CHECK(n->status.getValue() == "PHANTOM");
  CHECK(n->errorMessage.getValue() == "");
  CHECK(n->dataUnit.getValue() == "HU");
  CHECK(n->dataRange.getValue() == SbVec2f(v->minValue, v->maxValue));
  CHECK(n->loadedDimensions.getValue() == SbVec3i32(32, 32, 32));
  CHECK(n->loadedSpacing.getValue()[0] == Approx(250.0f / 32));
  // Texture coordinates to mm, centred: (0,0,0) -> -125 mm, (1,1,1) -> +125 mm.
  SbVec3f lo, hi;
  n->modelMatrix.getValue().multVecMatrix(SbVec3f(0, 0, 0), lo);
  n->modelMatrix.getValue().multVecMatrix(SbVec3f(1, 1, 1), hi);
  CHECK(lo[0] == Approx(-125.0f));
  CHECK(hi[2] == Approx(125.0f));
  // Reading the node again without a change loads nothing.
  CHECK(n->getVolume() == v);
  CHECK(n->getRevision() == 1);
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

TEST_CASE("SoLoadRaw: phantomPointSpread blurs the phantom and is part of what a load depends on", "[SoLoadRaw]") {
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->phantomSize = 24;
  const auto sharp = n->getVolume();
  REQUIRE(sharp);
  n->phantomPointSpread = 2.0f;
  const auto blurred = n->getVolume();
  REQUIRE(blurred);
  CHECK(blurred != sharp);
  CHECK(n->getRevision() == 2);
  // A wider spread lowers the bone's peak (partial volume with the brain and scalp around it).
  CHECK(blurred->maxValue < sharp->maxValue);
  n->phantomPointSpread = 1.0f;
  REQUIRE(n->getVolume());
  CHECK(n->getVolume()->voxels == sharp->voxels);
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

TEST_CASE("SoLoadRaw: phantomCoverage and the orientation outputs", "[SoLoadRaw]") {
  auto* n = new SoLoadRaw;
  Ref keep(n);
  n->phantomSize = 32;
  const auto cta = n->getVolume();
  REQUIRE(cta);
  n->phantomCoverage = SoLoadRaw::FULL_HEAD;
  const auto full = n->getVolume();
  CHECK(n->getRevision() == 2);
  CHECK(full->voxels != cta->voxels);
  // The vertex (top slices) is scanned only with the full head.
  const auto topMax = [](const shapetf::Volume& v) {
    float m = -2000.0f;
    for (int j = 0; j < 32; ++j)
      for (int i = 0; i < 32; ++i) m = std::max(m, v.valueAt(i, j, 28));
    return m;
  };
  CHECK(topMax(*cta) == -1000.0f);
  CHECK(topMax(*full) > 500.0f);

  // A NIfTI file whose sform mirrors x and y (RAS identity, as most files): the model matrix turns
  // the centred box into LPS, the patient matrix puts voxel centres at the file's positions.
  const std::string dir = shapetf::test::makeTempDir("soloadraw-orientation");
  std::string h(352, '\0');
  const auto put = [&](int at, auto v) { std::memcpy(&h[static_cast<std::size_t>(at)], &v, sizeof v); };
  put(0, std::int32_t{348});
  put(40, std::int16_t{3});
  for (int a = 0; a < 3; ++a) put(42 + 2 * a, std::int16_t{2});
  put(70, std::int16_t{2}); // UINT8
  put(72, std::int16_t{8});
  for (int a = 0; a < 3; ++a) put(80 + 4 * a, 2.0f);
  put(108, 352.0f);
  put(254, std::int16_t{1});
  const float srow[3][4] = {{2, 0, 0, -1}, {0, 2, 0, -1}, {0, 0, 2, 7}};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(280 + 16 * r + 4 * c, srow[r][c]);
  std::memcpy(&h[344], "n+1\0", 4);
  std::ofstream(dir + "/ras.nii", std::ios::binary) << h << std::string(8, '\x05');
  n->fileName = (dir + "/ras.nii").c_str();
  REQUIRE(n->getVolume());
  INFO(n->errorMessage.getValue().getString());
  SbVec3f lo, first;
  n->modelMatrix.getValue().multVecMatrix(SbVec3f(0, 0, 0), lo);
  CHECK(lo == SbVec3f(2, 2, -2)); // the box corner of texture (0,0,0) is on the patient's right, anterior
  n->patientMatrix.getValue().multVecMatrix(SbVec3f(0.25f, 0.25f, 0.25f), first); // voxel (0,0,0)'s centre
  CHECK(first[0] == Approx(1.0f));
  CHECK(first[1] == Approx(1.0f));
  CHECK(first[2] == Approx(7.0f));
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
