// `shapetf pca train / apply / loo`: outputs, files and every bad-input exit.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <sys/wait.h>

using shapetf::test::sourcePath;

namespace {

struct Result {
  int code = -1;
  std::string output; // stdout and stderr together
};

Result run(const std::string& args) {
  Result r;
  const std::string command = std::string(SHAPETF_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe);
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string ctaFiles() {
  std::string s;
  for (int i = 1; i <= 12; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "iv/tf/cta_%02d.iv", i);
    s += " " + sourcePath(name);
  }
  return s;
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

} // namespace

TEST_CASE("shapetf pca train: the Table 7.3 figures and a model file", "[pca]") {
  const std::string dir = shapetf::test::makeTempDir("pca-train");
  const Result r = run("pca train" + ctaFiles() + " -o " + dir + "/model.iv");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("trained on 12 TFs of 10 parameters") != std::string::npos);
  CHECK(r.output.find("95.62") != std::string::npos);
  CHECK(r.output.find("99.59") != std::string::npos);
  CHECK(r.output.find("1 of 5 components") != std::string::npos);

  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/model.iv", &error);
  INFO(error);
  REQUIRE(root);
  root->ref();
  auto* pca = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  REQUIRE(pca);
  CHECK(pca->numTFs.getValue() == 12);
  CHECK(pca->numEigenvectors.getValue() == 1);
  CHECK(std::string(pca->tfNames[0].getString()) == "cta_01");
  CHECK(pca->percentages[0] == Approx(95.6247).margin(0.01));
  root->unref();

  const Result json = run("pca train" + ctaFiles() + " --keep 0.99 --json -o " + dir + "/model99.iv");
  INFO(json.output);
  REQUIRE(json.code == 0);
  CHECK(json.output.find("\"numEigenvectors\": 2") != std::string::npos);
  CHECK(json.output.find("\"informationPercentage\": 0.99") != std::string::npos);
  CHECK(json.output.find("\"cumulatedPercentages\": [95.62") != std::string::npos);
  CHECK(json.output.find("\"numTFs\": 12") != std::string::npos);
}

TEST_CASE("shapetf pca apply: sliders to a valid TF file", "[pca]") {
  const std::string dir = shapetf::test::makeTempDir("pca-apply");
  REQUIRE(run("pca train" + ctaFiles() + " -o " + dir + "/model.iv").code == 0);
  const Result r = run("pca apply " + dir + "/model.iv --slider 0.6 -o " + dir + "/tf.iv");
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("output written") != std::string::npos);
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(dir + "/tf.iv", &error);
  REQUIRE(root);
  root->ref();
  auto* tf = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  REQUIRE(tf);
  for (const auto& t : tf->toModel().trapezoids) CHECK(shapetf::isValid(t));
  // The committed pca_D.iv is the same slider position.
  SoSeparator* d = ShapeTF::readIvFile(sourcePath("iv/tf/pca_D.iv"), &error);
  REQUIRE(d);
  d->ref();
  auto* tfD = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(d, SoTFParams1D::getClassTypeId()));
  CHECK(tf->getParameterVector() == tfD->getParameterVector());
  d->unref();
  root->unref();
  // s = 0 limits the vessel height to the smallest stored one and says so.
  const Result a = run("pca apply " + dir + "/model.iv --slider 0 -o " + dir + "/a.iv");
  CHECK(a.code == 0);
  CHECK(a.output.find("limited to 0.113") != std::string::npos);
}

TEST_CASE("shapetf pca loo: a table per held-out TF and a summary", "[pca]") {
  const Result r = run("pca loo" + ctaFiles());
  INFO(r.output);
  REQUIRE(r.code == 0);
  CHECK(r.output.find("leave-one-out on 12 TFs of 10 parameters") != std::string::npos);
  CHECK(r.output.find("cta_12.iv") != std::string::npos);
  CHECK(r.output.find("summary") != std::string::npos);
  // Rows k = 0..5 in the summary: with all five components every held-out TF comes back.
  const size_t at = r.output.find("\n  5     12 ");
  REQUIRE(at != std::string::npos);
  CHECK(r.output.find("0.0000", at) < r.output.find('\n', at + 1));
}

TEST_CASE("shapetf pca: bad input exits 2 with a message", "[pca]") {
  const std::string dir = shapetf::test::makeTempDir("pca-bad");
  const std::string one = sourcePath("iv/tf/cta_01.iv");
  const std::string two = sourcePath("iv/tf/cta_02.iv");
  const std::string three = sourcePath("iv/tf/cta_03.iv");
  writeText(dir + "/three.iv",
            "#Inventor V2.1 ascii\nSoTFParams1D { trapezoids [ SoTrapezoid { }, SoTrapezoid { lowerLeft 0.1 "
            "upperLeft 0.15 upperRight 0.2 lowerRight 0.22 }, SoTrapezoid { lowerLeft 0.8 upperLeft 0.85 upperRight 0.9 "
            "lowerRight 0.95 } ] }\n");
  writeText(dir + "/notf.iv", "#Inventor V2.1 ascii\nSeparator { Cube { } }\n");
  writeText(dir + "/garbage.iv", "this is not an Inventor file\n");
  REQUIRE(run("pca train " + one + " " + two + " " + three + " -o " + dir + "/m.iv").code == 0);
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"pca train " + one + " " + dir + "/three.iv -o " + dir + "/x.iv", "three.iv: has 15 parameters"},
      {"pca train " + one + " -o " + dir + "/x.iv", "at least two TF files, got 1"},
      {"pca train " + one + " " + dir + "/notf.iv -o " + dir + "/x.iv", "notf.iv: holds no SoTFParams1D"},
      {"pca train " + one + " " + dir + "/garbage.iv -o " + dir + "/x.iv", "garbage.iv"},
      {"pca train " + one + " " + two + " --keep 0 -o " + dir + "/x.iv", "outside (0, 1]"},
      {"pca train " + one + " " + two + " --keep 1.5 -o " + dir + "/x.iv", "outside (0, 1]"},
      {"pca train " + one + " " + two + " --keep abc -o " + dir + "/x.iv", "\"abc\" is not a number"},
      {"pca train " + one + " " + one + " -o " + dir + "/x.iv", "identical TF"},
      {"pca train " + one + " " + two, "no model file"},
      {"pca train " + one + " " + two + " --bogus -o " + dir + "/x.iv", "unknown option \"--bogus\""},
      {"pca apply " + dir + "/m.iv --slider 1.5 -o " + dir + "/t.iv", "--slider 1.5 is outside [0, 1]"},
      {"pca apply " + dir + "/m.iv --slider -0.1 -o " + dir + "/t.iv", "outside [0, 1]"},
      {"pca apply " + dir + "/m.iv --slider 0.2 --slider 0.3 -o " + dir + "/t.iv", "keeps 1 components, got 2"},
      {"pca apply " + dir + "/m.iv -o " + dir + "/t.iv", "no --slider"},
      {"pca apply " + one + " --slider 0.5 -o " + dir + "/t.iv", "holds no SoPCA"},
      {"pca apply " + dir + "/missing.iv --slider 0.5 -o " + dir + "/t.iv", "cannot open"},
      {"pca loo " + one + " " + two, "at least three TF files, got 2"},
      {"pca loo " + one + " " + two + " " + dir + "/three.iv", "three.iv: has 15 parameters"},
      {"pca", "needs a subcommand"},
      {"pca fit " + one, "unknown subcommand \"fit\""},
  };
  for (const auto& c : cases) {
    const Result r = run(c.args);
    INFO(c.args << "\n" << r.output);
    CHECK(r.code == 2);
    CHECK(r.output.find(c.message) != std::string::npos);
  }
  // Nothing was written by the failed trains and applies.
  CHECK_FALSE(std::ifstream(dir + "/x.iv").good());
  CHECK_FALSE(std::ifstream(dir + "/t.iv").good());
}

TEST_CASE("shapetf pca: --help on each subcommand", "[pca]") {
  for (const char* sub : {"", " train", " apply", " loo"}) {
    const Result r = run(std::string("pca") + sub + " --help");
    INFO(sub << "\n" << r.output);
    CHECK(r.code == 0);
    CHECK(r.output.find("usage: shapetf pca") != std::string::npos);
  }
  CHECK(run("pca train --help").output.find("--keep F") != std::string::npos);
  CHECK(run("--help").output.find("pca") != std::string::npos);
}
