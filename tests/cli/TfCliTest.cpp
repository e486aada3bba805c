// `shapetf tf apply / tissues` and the per-tissue options of `shapetf pca`.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <fstream>
#include <string>
#include <vector>

using shapetf::test::runShapetf;
using shapetf::test::sourcePath;

namespace {

std::vector<std::string> ctaFiles() {
  std::vector<std::string> out;
  for (int i = 1; i <= 12; ++i) out.push_back(shapetf::test::ctaPath(i));
  return out;
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

} // namespace

TEST_CASE("shapetf tf apply: a command to a TF file", "[cli][semantic]") {
  const std::string dir = shapetf::test::makeTempDir("tf-apply");
  const auto r = runShapetf({"tf", "apply", sourcePath("iv/tf/cta_01.iv"), "make the vessels more opaque", "-o", dir + "/out.iv"});
  INFO(r.out << r.err);
  REQUIRE(r.exitCode == 0);
  CHECK(r.out.find("more opaque vessels: 1 trapezoid") != std::string::npos);
  std::string error;
  SoTFParams1D* tf = shapetf::test::loadTransferFunction(dir + "/out.iv", &error);
  REQUIRE(tf);
  CHECK(tf->getTrapezoid(1)->height.getValue() == Approx(0.2274 + 0.25 * (1 - 0.2274)));
  CHECK(tf->getTrapezoid(1)->tissue.getValue() == "vessels");
  CHECK(tf->getTrapezoid(0)->lowerLeft.getValue() == 0.4662f);
  tf->unref();
}

TEST_CASE("shapetf tf apply: what is not understood writes nothing and exits 2", "[cli][semantic]") {
  const std::string dir = shapetf::test::makeTempDir("tf-apply-bad");
  const auto r = runShapetf({"tf", "apply", sourcePath("iv/tf/cta_01.iv"), "make the vessles glow", "-o", dir + "/out.iv"});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("not understood: \"vessles\", \"glow\"") != std::string::npos);
  CHECK(r.err.find("tissues: vessels (") != std::string::npos);
  CHECK_FALSE(exists(dir + "/out.iv"));
  const auto noOut = runShapetf({"tf", "apply", sourcePath("iv/tf/cta_01.iv"), "sharpen bone"});
  CHECK(noOut.exitCode == 2);
  CHECK(noOut.err.find("-o OUT.iv") != std::string::npos);
  const auto constrainAlone = runShapetf({"tf", "apply", sourcePath("iv/tf/cta_01.iv"), "sharpen bone", "--constrain", "-o", dir + "/x.iv"});
  CHECK(constrainAlone.err.find("--constrain needs --pca") != std::string::npos);
  const auto tissues = runShapetf({"tf", "tissues", sourcePath("iv/tf/cta_01.iv")});
  CHECK(tissues.out == "trapezoid 0: bone\ntrapezoid 1: vessels\n");
}

TEST_CASE("shapetf pca: per-tissue training, a tissue slider and leave-one-out", "[cli][pca][semantic]") {
  const std::string dir = shapetf::test::makeTempDir("pca-tissue");
  std::vector<std::string> train = {"pca", "train"};
  for (const auto& f : ctaFiles()) train.push_back(f);
  train.insert(train.end(), {"--per-tissue", "-o", dir + "/model.iv"});
  const auto t = runShapetf(train);
  INFO(t.out << t.err);
  REQUIRE(t.exitCode == 0);
  CHECK(t.out.find("per-tissue models: bone: no model") != std::string::npos);
  const auto a = runShapetf({"pca", "apply", dir + "/model.iv", "--tissue", "vessels=1", "-o", dir + "/tf.iv"});
  INFO(a.out << a.err);
  REQUIRE(a.exitCode == 0);
  CHECK(a.out.find("moved vessels") != std::string::npos);
  const auto bone = runShapetf({"pca", "apply", dir + "/model.iv", "--tissue", "bone=1", "-o", dir + "/b.iv"});
  CHECK(bone.exitCode == 2);
  CHECK(bone.err.find("no slider for that tissue (tissues with a slider: vessels)") != std::string::npos);
  // The constrained command on the same model.
  const auto c = runShapetf({"tf", "apply", sourcePath("iv/tf/cta_01.iv"), "sharpen the vessels", "--pca", dir + "/model.iv",
                             "--constrain", "-o", dir + "/c.iv"});
  INFO(c.out << c.err);
  CHECK(c.exitCode == 0);
  CHECK(c.out.find("constrained to the model") != std::string::npos);
  std::vector<std::string> loo = {"pca", "loo"};
  for (const auto& f : ctaFiles()) loo.push_back(f);
  loo.push_back("--per-tissue");
  const auto l = runShapetf(loo);
  INFO(l.out << l.err);
  REQUIRE(l.exitCode == 0);
  CHECK(l.out.find("per-tissue leave-one-out on 12 TFs of 10 parameters (trapezoids: bone, vessels)") != std::string::npos);
  CHECK(l.out.find("global model | per-tissue models") != std::string::npos);
  // With all five components both reconstruct every edge point.
  const size_t at = l.out.find("\n  5     12 ");
  REQUIRE(at != std::string::npos);
  const std::string row = l.out.substr(at + 1, l.out.find('\n', at + 1) - at - 1);
  CHECK(row.find("0.0000     0.0000") != std::string::npos);
  // Files that name their trapezoids differently are refused.
  std::string swapped = shapetf::test::readTextFile(sourcePath("iv/tf/cta_02.iv"));
  swapped.replace(swapped.find("\"bone\""), 6, "\"vessels\"");
  swapped.replace(swapped.rfind("\"vessels\""), 9, "\"bone\"");
  std::ofstream(dir + "/swapped.iv") << swapped;
  const auto bad = runShapetf({"pca", "loo", sourcePath("iv/tf/cta_01.iv"), dir + "/swapped.iv",
                               sourcePath("iv/tf/cta_03.iv"), "--per-tissue"});
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("swapped.iv names trapezoid 0 \"vessels\"") != std::string::npos);
}

TEST_CASE("shapetf pca apply and tf tissues on the shipped network pca.iv", "[cli][pca][semantic]") {
  const std::string dir = shapetf::test::makeTempDir("pca-network-tissue");
  const std::string network = sourcePath("iv/networks/pca.iv");
  const auto names = runShapetf({"tf", "tissues", network});
  INFO(names.out << names.err);
  REQUIRE(names.exitCode == 0);
  CHECK(names.out.find("trapezoid 0: bone") != std::string::npos);
  CHECK(names.out.find("trapezoid 1: vessels") != std::string::npos);
  const auto a = runShapetf({"pca", "apply", network, "--tissue", "vessels=0.8", "-o", dir + "/tf.iv"});
  INFO(a.out << a.err);
  REQUIRE(a.exitCode == 0);
  CHECK(a.out.find("moved vessels") != std::string::npos);
  std::string error;
  SoTFParams1D* tf = shapetf::test::loadTransferFunction(dir + "/tf.iv", &error);
  REQUIRE(tf);
  CHECK(tf->getTrapezoid(0)->lowerLeft.getValue() == 0.4662f); // the bone ramp stays
  CHECK(tf->getTrapezoid(1)->tissue.getValue() == "vessels");
  tf->unref();
}
