// `shapetf convert --to 2d`, `shapetf pca train/apply/loo` and `shapetf lut` on 2D TF files
// (issue 16): lossless conversion (every 2D LUT row is the 1D LUT), refusals that name file and
// value and leave the output alone, an SoPCA over 2D files, and 1D/2D mixing refused.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/LutSampler2D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

using shapetf::test::ctaPath;
using shapetf::test::runShapetf;

namespace {

std::string convert(const std::string& in, const std::string& out) {
  const auto r = runShapetf({"convert", "--to", "2d", in, "-o", out});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  return out;
}

// cta_i converted in this process (the CLI conversion has its own tests), its vessel primitive
// limited to a low-gradient band that varies with i when `band`: cheaper than a process per file.
std::string converted(const std::string& dir, int i, bool band) {
  std::string error;
  SoTFParams1D* one = shapetf::test::loadTransferFunction(ctaPath(i), &error);
  REQUIRE(one);
  shapetf::TransferFunction2D tf = shapetf::toTransferFunction2D(one->toModel());
  one->unref();
  if (band) {
    tf.primitives[1].gradientUpperRight = 0.10f + 0.01f * i;
    tf.primitives[1].gradientLowerRight = 0.25f + 0.005f * i;
  }
  auto* p = new SoTFParams2D;
  p->ref();
  p->setFromModel(tf);
  const std::string path = dir + (band ? "/banded_" : "/c") + std::to_string(i) + ".iv";
  REQUIRE(ShapeTF::writeIvFile(path, p, &error));
  p->unref();
  return path;
}

} // namespace

TEST_CASE("convert --to 2d is lossless: every row of the 2D LUT is the 1D LUT, for all twelve CTA TFs", "[cli][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("convert-2d");
  for (int i = 1; i <= 12; ++i) {
    const std::string out = convert(ctaPath(i), dir + "/cta_2d.iv");
    std::string error;
    SoTFParams1D* one = shapetf::test::loadTransferFunction(ctaPath(i), &error);
    REQUIRE(one);
    SoTFParams2D* two = SoTFParams2D::readFile(out, &error);
    INFO(error);
    REQUIRE(two);
    const shapetf::TransferFunction tf1 = one->toModel();
    const shapetf::TransferFunction2D tf2 = two->toModel();
    CHECK(shapetf::valueAxis(tf2).trapezoids == tf1.trapezoids); // tissue names, colours, flags kept
    CHECK(tf2.gradientMin == 0.0f);
    CHECK(tf2.gradientMax == 1000.0f);
    const int m = i == 1 ? 256 : 4;
    const shapetf::Lut lut1 = shapetf::sampleLut(tf1);
    const shapetf::Lut2D lut2 = shapetf::sampleLut2D(tf2, m);
    REQUIRE(lut2.size() == lut1.size() * m);
    int differing = 0;
    for (int g = 0; g < m; ++g)
      for (int v = 0; v < lut1.size(); ++v) {
        const int k = lut2.index(v, g);
        if (lut2.alpha[k] != lut1.alpha[v] || !(lut2.colors[k] == lut1.colors[v])) ++differing;
      }
    INFO("cta_" << i);
    CHECK(differing == 0);
    two->unref();
    one->unref();
  }
}

TEST_CASE("convert refuses bad input by name and leaves the output file as it was", "[cli][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("convert-2d-bad");
  const std::string out = dir + "/out.iv";
  std::ofstream(out) << "old contents\n";
  const std::string invalid = dir + "/invalid.iv";
  std::ofstream(invalid) << "#Inventor V2.1 ascii\nSoTFParams1D { trapezoids SoTrapezoid { upperLeft 0.7 upperRight 0.6 } }\n";
  const std::string twoD = convert(ctaPath(1), dir + "/two.iv");
  struct Case {
    std::vector<std::string> args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"convert", ctaPath(1), "-o", out}, "no target given (--to 2d)"},
      {{"convert", "--to", "3d", ctaPath(1), "-o", out}, "--to \"3d\" is not a known target"},
      {{"convert", "--to", "2d", ctaPath(1)}, "no output file given"},
      {{"convert", "--to", "2d", ctaPath(1), "-o", out, "--gradient-range", "9", "9"}, "9 .. 9 HU/mm is empty"},
      {{"convert", "--to", "2d", ctaPath(1), "-o", out, "--gradient-range", "0", "x"}, "\"x\" is not a number"},
      {{"convert", "--to", "2d", invalid, "-o", out}, "invalid.iv: not converted: trapezoid 0: upperLeft 0.7 > upperRight 0.6"},
      {{"convert", "--to", "2d", twoD, "-o", out}, "holds no SoTFParams1D"},
      {{"convert", "--to", "2d", dir + "/missing.iv", "-o", out}, "missing.iv"},
  };
  for (const Case& c : cases) {
    const auto r = runShapetf(c.args);
    INFO(r.err);
    CHECK(r.exitCode == 2);
    CHECK(r.err.find(c.expected) != std::string::npos);
    CHECK(shapetf::test::readTextFile(out) == "old contents\n");
  }
}

TEST_CASE("pca train reads 2D files into an SoPCA: converted files give the 1D figures, bands add variance",
          "[cli][tf2d][pca]") {
  const std::string dir = shapetf::test::makeTempDir("pca-2d");
  std::vector<std::string> args = {"pca", "train"};
  for (int i = 1; i <= 12; ++i) args.push_back(converted(dir, i, false));
  args.insert(args.end(), {"-o", dir + "/model.iv"});
  auto r = runShapetf(args);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  // The gradient entries of converted files are constant: the variance, and so Table 7.3's
  // percentages, are the 1D ones.
  CHECK(r.out.find("trained on 12 2D TFs of 18 parameters (2 primitives x 9)") != std::string::npos);
  CHECK(r.out.find("95.62") != std::string::npos);
  // The model file holds an SoPCA over the 2D vectors, its description an SoTFParams2D at the mean.
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/model.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* pca = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  REQUIRE(pca);
  CHECK(pca->numParamsPerTF.getValue() == 18);
  CHECK(pca->tfNames[0] == "c1");
  auto* mean = dynamic_cast<SoTFParams2D*>(pca->params.getValue());
  REQUIRE(mean);
  CHECK(mean->getTrapezoid(1)->tissue.getValue() == "vessels");
  for (int i = 0; i < 18; ++i) CHECK(mean->getParameterVector()[i] == Approx(pca->mean[i]).margin(1e-6));
  root->unref();

  std::vector<std::string> bandArgs = {"pca", "train", "--json"};
  for (int i = 1; i <= 12; ++i) bandArgs.push_back(converted(dir, i, true));
  bandArgs.insert(bandArgs.end(), {"-o", dir + "/model-banded.iv"});
  r = runShapetf(bandArgs);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("\"dimension\": 2") != std::string::npos);
  CHECK(r.out.find("\"numParamsPerTF\": 18") != std::string::npos);
  std::vector<float> meanBanded;
  root = ShapeTF::readIvFile(dir + "/model-banded.iv", &error);
  REQUIRE(root);
  root->ref();
  pca = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  REQUIRE(pca);
  mean = dynamic_cast<SoTFParams2D*>(pca->params.getValue());
  REQUIRE(mean);
  // The mean band: upperRight 0.10 + 0.01 * mean(i) = 0.165.
  CHECK(mean->getTrapezoid(1)->gradientUpperRight.getValue() == Approx(0.165f).margin(1e-6));
  meanBanded = mean->getParameterVector();
  root->unref();

  // apply writes the 2D output; loo reports the gradient error; --per-tissue fits the vessels.
  r = runShapetf({"pca", "apply", dir + "/model-banded.iv", "--slider", "1", "--slider", "0.5", "-o", dir + "/applied.iv"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  SoTFParams2D* applied = SoTFParams2D::readFile(dir + "/applied.iv", &error);
  INFO(error);
  REQUIRE(applied);
  CHECK(applied->check().empty());
  CHECK(applied->getParameterVector() != meanBanded);
  applied->unref();
  std::vector<std::string> loo = {"pca", "loo"};
  for (int i = 1; i <= 4; ++i) loo.push_back(converted(dir, i, true));
  r = runShapetf(loo);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("leave-one-out on 4 2D TFs of 18 parameters (2 primitives x 9)") != std::string::npos);
  CHECK(r.out.find("max gradient") != std::string::npos);
  loo.push_back("--per-tissue");
  r = runShapetf(loo);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("(trapezoids: bone, vessels)") != std::string::npos);
  bandArgs.insert(bandArgs.end() - 2, "--per-tissue");
  bandArgs.erase(std::find(bandArgs.begin(), bandArgs.end(), "--json"));
  r = runShapetf(bandArgs);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("per-tissue models: bone: no model") != std::string::npos);
}

TEST_CASE("pca train refuses mixed dimensions and different primitive counts, naming the files", "[cli][tf2d][pca]") {
  const std::string dir = shapetf::test::makeTempDir("pca-2d-bad");
  const std::string a = converted(dir, 1, false);
  const std::string b = converted(dir, 2, true);
  const std::string three = dir + "/three.iv";
  {
    std::string error;
    SoTFParams2D* p = SoTFParams2D::readFile(b, &error);
    REQUIRE(p);
    p->trapezoids.set1Value(2, new SoTrapezoid2D);
    REQUIRE(ShapeTF::writeIvFile(three, p, &error));
    p->unref();
  }
  auto r = runShapetf({"pca", "train", a, ctaPath(2), "-o", dir + "/m.iv"});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find(ctaPath(2) + ": is a 1D TF (SoTFParams1D, 5 parameters per trapezoid), " + a +
                   " a 2D one") != std::string::npos);
  r = runShapetf({"pca", "train", ctaPath(1), b, "-o", dir + "/m.iv"});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find(b + ": is a 2D TF (SoTFParams2D, 9 parameters per primitive)") != std::string::npos);
  r = runShapetf({"pca", "train", a, three, "-o", dir + "/m.iv"});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find(three + ": has 3 2D primitives (27 parameters), " + a + " has 2 (18)") != std::string::npos);
  r = runShapetf({"pca", "loo", a, b, three});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find(three + ": has 3 2D primitives (27 parameters), " + a + " has 2 (18)") != std::string::npos);
  r = runShapetf({"pca", "loo", ctaPath(1), ctaPath(2), a});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find(a + ": is a 2D TF (SoTFParams2D, 9 parameters per primitive), " + ctaPath(1) + " a 1D one") !=
        std::string::npos);
  CHECK_FALSE(std::ifstream(dir + "/m.iv").good());
}

TEST_CASE("the shipped 2D example reads, limits the vessels to low gradients and keeps the bone ramp", "[cli][tf2d]") {
  std::string error;
  SoTFParams2D* p = SoTFParams2D::readFile(shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv"), &error);
  INFO(error);
  REQUIRE(p);
  const shapetf::TransferFunction2D tf = p->toModel();
  REQUIRE(tf.primitives.size() == 2);
  CHECK(tf.primitives[0].value.tissue == "bone");
  CHECK(shapetf::coversFullGradientRange(tf.primitives[0]));
  CHECK(tf.primitives[1].value.tissue == "vessels");
  CHECK_FALSE(shapetf::coversFullGradientRange(tf.primitives[1]));
  // Its value axis is cta_01's.
  SoTFParams1D* one = shapetf::test::loadTransferFunction(ctaPath(1), &error);
  REQUIRE(one);
  CHECK(shapetf::valueAxis(tf).trapezoids == one->toModel().trapezoids);
  one->unref();
  p->unref();
}

TEST_CASE("shapetf lut on a 2D file prints the 2D table in SoLUT2D's order", "[cli][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("lut-2d");
  const std::string file = shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv");
  const auto r = runShapetf({"lut", file, "--bits", "4", "--gradient-entries", "2"});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  std::string error;
  SoTFParams2D* p = SoTFParams2D::readFile(file, &error);
  REQUIRE(p);
  shapetf::Lut2D lut;
  shapetf::sampleLut2D(p->toModel(), 16, 2, lut);
  const shapetf::TransferFunction2D tf = p->toModel();
  p->unref();
  std::istringstream lines(r.out);
  std::string line;
  std::getline(lines, line);
  CHECK(line == "index,v,g,value,gradient,r,g,b,a");
  int rows = 0;
  while (std::getline(lines, line)) {
    int index = 0, v = 0, g = 0;
    double value = 0, gradient = 0, cr = 0, cg = 0, cb = 0, a = 0;
    REQUIRE(std::sscanf(line.c_str(), "%d,%d,%d,%lf,%lf,%lf,%lf,%lf,%lf", &index, &v, &g, &value, &gradient, &cr, &cg,
                        &cb, &a) == 9);
    CHECK(index == g * 16 + v);
    CHECK(value == Approx(tf.dataMin + v / 16.0 * (tf.dataMax - tf.dataMin)));
    CHECK(gradient == Approx(tf.gradientMin + (g + 0.5) / 2 * (tf.gradientMax - tf.gradientMin)));
    CHECK(a == Approx(lut.alpha[index]).margin(1e-6));
    ++rows;
  }
  CHECK(rows == 32);
  const auto bad = runShapetf({"lut", ctaPath(1), "--gradient-entries", "8"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("is a 1D TF (SoTFParams1D), its table has one row") != std::string::npos);
  const auto range = runShapetf({"lut", file, "--gradient-entries", "0"});
  CHECK(range.exitCode == 2);
  CHECK(range.err.find("--gradient-entries \"0\" is not a whole number in [1, 4096]") != std::string::npos);
}

TEST_CASE("shapetf check lists the violations of a 2D file on both axes", "[cli][tf2d]") {
  const std::string dir = shapetf::test::makeTempDir("check-2d");
  const std::string bad = dir + "/bad.iv";
  std::ofstream(bad) << "#Inventor V2.1 ascii\nSoTFParams2D { trapezoids [ SoTrapezoid2D { height 1.5 gradientUpperLeft 0.6"
                        " gradientUpperRight 0.4 } ] gradientRange 900 100 }\n";
  auto r = runShapetf({"check", bad});
  CHECK(r.exitCode == 1);
  CHECK(r.out.find("SoTFParams2D.gradientRange: gradient range 900 .. 100 HU/mm is reversed") != std::string::npos);
  CHECK(r.out.find("trapezoids[0] height: height 1.5 is outside [0, 1]") != std::string::npos);
  CHECK(r.out.find("trapezoids[0] gradientUpperRight: gradientUpperLeft 0.6 > gradientUpperRight 0.4") !=
        std::string::npos);
  r = runShapetf({"check", shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv")});
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("valid (2 2D primitives)") != std::string::npos);
}

TEST_CASE("pca expert-2d is deterministic, keeps the value axis and puts the band between vessels and bone edges",
          "[cli][tf2d][pca]") {
  const std::string dir = shapetf::test::makeTempDir("expert-2d");
  // A 48^3 phantom keeps this cheap; the shipped set is made at 256^3 (scripts/make-cta-2d-tfs.sh).
  const std::vector<std::string> args = {"pca", "expert-2d", ctaPath(1), ctaPath(2), "-d", dir, "--phantom-size", "48"};
  auto r = runShapetf(args);
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  const std::string first = shapetf::test::readTextFile(dir + "/cta_01_2d.iv");
  const std::string second = shapetf::test::readTextFile(dir + "/cta_02_2d.iv");
  r = runShapetf(args);
  REQUIRE(r.exitCode == 0);
  CHECK(shapetf::test::readTextFile(dir + "/cta_01_2d.iv") == first);
  CHECK(first.find("# CTA_01 as a 2D expert TF") != std::string::npos);
  CHECK(first.find("Measured on the 48^3 CTA head phantom") != std::string::npos);
  std::string error;
  for (int i = 1; i <= 2; ++i) {
    SoTFParams2D* p = SoTFParams2D::readFile(dir + (i == 1 ? "/cta_01_2d.iv" : "/cta_02_2d.iv"), &error);
    INFO(error);
    REQUIRE(p);
    SoTFParams1D* one = shapetf::test::loadTransferFunction(ctaPath(i), &error);
    REQUIRE(one);
    const std::vector<float> v1 = one->getParameterVector();
    const std::vector<float> v2 = p->getParameterVector();
    one->unref();
    for (int k = 0; k < 2; ++k)
      for (int e = 0; e < 5; ++e) CHECK(v2[k * 9 + e] == v1[k * 5 + e]);
    // Bone: the whole gradient range; vessels: from 0, plateau end below the zero, both in range.
    CHECK(v2[5] == 0.0f);
    CHECK(v2[6] == 1.0f);
    CHECK(v2[14] == 0.0f);
    CHECK(v2[16] == 0.0f);
    CHECK(v2[17] > 0.1f);
    CHECK(v2[17] < v2[15]);
    CHECK(v2[15] < 1.0f);
    CHECK(p->check().empty());
    p->unref();
  }
  // The shipped set's headers say how each file was made.
  for (int i = 1; i <= 12; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "iv/tf/2d/cta_%02d_2d.iv", i);
    const std::string text = shapetf::test::readTextFile(shapetf::test::sourcePath(name));
    INFO(name);
    CHECK(text.find("`shapetf pca expert-2d`") != std::string::npos);
    CHECK(text.find("Measured on the 256^3 CTA head phantom") != std::string::npos);
  }
  // Refusals name the file.
  r = runShapetf({"pca", "expert-2d", ctaPath(1), "-d", dir, "--phantom-size", "7"});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("--phantom-size 7 is not a whole number in [8, 512]") != std::string::npos);
  r = runShapetf({"pca", "expert-2d", shapetf::test::sourcePath("iv/tf/2d/cta_01_2d.iv"), "-d", dir});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("cta_01_2d.iv: is a 2D TF already") != std::string::npos);
  r = runShapetf({"pca", "expert-2d", ctaPath(1)});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("no output folder given (-d DIR)") != std::string::npos);
}

TEST_CASE("pca expert-2d at 256^3 remakes the shipped cta_01_2d.iv and cta_07_2d.iv byte for byte", "[cli][tf2d][pca]") {
  const std::string dir = shapetf::test::makeTempDir("expert-2d-256");
  auto r = runShapetf({"pca", "expert-2d", ctaPath(1), ctaPath(7), "-d", dir});
  INFO(r.err);
  REQUIRE(r.exitCode == 0);
  for (const char* name : {"cta_01_2d.iv", "cta_07_2d.iv"}) {
    INFO(name);
    CHECK(shapetf::test::readTextFile(dir + "/" + name) ==
          shapetf::test::readTextFile(shapetf::test::sourcePath(std::string("iv/tf/2d/") + name)));
  }
}
