// SoLoadRaw with an empty fileName: the built-in phantom, its size, point spread and coverage,
// and the orientation outputs it sets.
#include "NodeRef.h"
#include "support/TestSupport.h"

#include <ShapeTF/core/Volume.h>
#include <ShapeTF/nodes/SoLoadRaw.h>

#include <Inventor/SbLinear.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>

using shapetf::test::Ref;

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
