// `shapetf import` and `shapetf export`: files written, the report, and bad input leaving no file.
#include <catch2/catch.hpp>

#include "support/TestSupport.h"

#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <filesystem>
#include <fstream>

using Catch::Matchers::Contains;
using shapetf::test::runShapetf;

namespace {

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* kTwoPresets =
    "<MRML>\n"
    " <VolumeProperty name=\"CT-Box\" shade=\"1\" scalarOpacity=\"8 -1000 0 0 0 0 0.5 1000 0.5\""
    " colorTransfer=\"8 -1000 0 0 0 1000 1 1 1\"/>\n"
    " <VolumeProperty name=\"MR-Ramp\" shade=\"0\" scalarOpacity=\"6 0 0 100 0 400 1\""
    " colorTransfer=\"8 0 1 0 0 400 1 1 0\"/>\n"
    "</MRML>\n";

} // namespace

TEST_CASE("shapetf import --name writes one TF file with the shading mapped", "[interop][cli]") {
  const std::string dir = shapetf::test::makeTempDir("import-name");
  const std::string in = writeFile(dir, "two.xml", kTwoPresets);
  const auto r = runShapetf({"import", "slicer", in, "--name", "CT-Box", "-o", dir + "/box.iv"});
  REQUIRE(r.exitCode == 0);
  CHECK_THAT(r.out, Contains("| CT-Box | 1 | 1 | exact |"));
  SoTFParams1D* params = shapetf::test::loadTransferFunction(dir + "/box.iv");
  REQUIRE(params);
  const auto tf = params->toModel();
  params->unref();
  CHECK(tf.dataMin == -1000.0f);
  CHECK(tf.dataMax == 1000.0f);
  REQUIRE(tf.trapezoids.size() == 1);
  CHECK(tf.trapezoids[0].isSimple);
  CHECK(tf.trapezoids[0].lowerLeft == 0.5f);
  CHECK(tf.trapezoids[0].height == 0.5f);
  const std::string text = shapetf::test::readTextFile(dir + "/box.iv");
  CHECK_THAT(text, Contains("shading TRUE"));
  CHECK_THAT(text, Contains("ambient 0.1, diffuse 0.7"));
  // The lut command reads it like any TF file.
  const auto lut = runShapetf({"lut", dir + "/box.iv", "--bits", "2"});
  REQUIRE(lut.exitCode == 0);
  CHECK_THAT(lut.out, Contains("2,0,0.5,0.5,0.5,0.5"));
}

TEST_CASE("shapetf import --all writes one file per preset, --list names them", "[interop][cli]") {
  const std::string dir = shapetf::test::makeTempDir("import-all");
  const std::string in = writeFile(dir, "two.xml", kTwoPresets);
  const auto list = runShapetf({"import", "slicer", in, "--list"});
  REQUIRE(list.exitCode == 0);
  CHECK(list.out == "CT-Box\nMR-Ramp\n");
  const auto r = runShapetf({"import", "slicer", in, "--all", "-o", dir + "/out"});
  REQUIRE(r.exitCode == 0);
  CHECK(std::filesystem::exists(dir + "/out/CT-Box.iv"));
  CHECK(std::filesystem::exists(dir + "/out/MR-Ramp.iv"));
  CHECK_THAT(shapetf::test::readTextFile(dir + "/out/MR-Ramp.iv"), Contains("shading FALSE"));
}

TEST_CASE("shapetf import --tissue names the primitives of the presets it names, refuses bad names", "[interop][cli]") {
  const std::string dir = shapetf::test::makeTempDir("import-tissue");
  const std::string in = writeFile(dir, "two.xml", kTwoPresets);
  const auto r = runShapetf({"import", "slicer", in, "--all", "-o", dir + "/out", "--tissue", "CT-Box=bone"});
  REQUIRE(r.exitCode == 0);
  SoTFParams1D* box = shapetf::test::loadTransferFunction(dir + "/out/CT-Box.iv");
  SoTFParams1D* ramp = shapetf::test::loadTransferFunction(dir + "/out/MR-Ramp.iv");
  REQUIRE(box);
  REQUIRE(ramp);
  const auto boxTf = box->toModel();
  const auto rampTf = ramp->toModel();
  box->unref();
  ramp->unref();
  REQUIRE(boxTf.trapezoids.size() == 1);
  CHECK(boxTf.trapezoids[0].tissue == "bone");
  REQUIRE_FALSE(rampTf.trapezoids.empty());
  for (const auto& t : rampTf.trapezoids) CHECK(t.tissue.empty());
  // A preset that is not imported, or a name that is not a tissue word: nothing written.
  for (const char* bad : {"CT-Nope=bone", "CT-Box=two words", "CT-Box=", "bone"}) {
    INFO(bad);
    const auto b = runShapetf({"import", "slicer", in, "--all", "-o", dir + "/bad", "--tissue", bad});
    CHECK(b.exitCode == 2);
    CHECK_THAT(b.err, Contains("--tissue"));
    CHECK_FALSE(std::filesystem::exists(dir + "/bad"));
  }
}

TEST_CASE("shapetf import refuses bad input, names file, preset and value, writes nothing", "[interop][cli][errors]") {
  const std::string dir = shapetf::test::makeTempDir("import-bad");
  struct Case {
    const char* file;
    const char* text;
    const char* format;
    const char* message;
  };
  const Case cases[] = {
      {"bad.xml", "<MRML><VolumeProperty name='x' scalarOpacity='2 0 0'", "slicer", "bad.xml line 1: malformed XML"},
      {"count.xml", "<MRML><VolumeProperty name='P' scalarOpacity='4 0 0 1' colorTransfer='4 0 0 0 0'/></MRML>",
       "slicer", "count.xml, preset \"P\": scalarOpacity says 4 values but has 3"},
      {"order.xml", "<MRML><VolumeProperty name='Q' scalarOpacity='4 9 0 1 1' colorTransfer='4 0 0 0 0'/></MRML>",
       "slicer", "order.xml, preset \"Q\": opacity point 1 at 1 lies left of point 0 at 9"},
      {"range.xml", "<MRML><VolumeProperty name='R' scalarOpacity='4 0 0 1 -0.5' colorTransfer='4 0 0 0 0'/></MRML>",
       "slicer", "range.xml, preset \"R\": opacity of point 1 (at 1) is -0.5, outside [0, 1]"},
      {"bad.json", "[{\"Name\": \"J\", \"Points\": [0, 0, 0.5", "paraview", "bad.json: malformed JSON"},
  };
  for (const auto& c : cases) {
    INFO(c.file);
    const std::string in = writeFile(dir, c.file, c.text);
    const std::string out = dir + "/" + c.file + ".iv";
    const auto r = runShapetf({"import", c.format, in, "-o", out});
    CHECK(r.exitCode == 2);
    CHECK_THAT(r.err, Contains(c.message));
    CHECK_FALSE(std::filesystem::exists(out));
  }
  const std::string two = writeFile(dir, "two.xml", kTwoPresets);
  const auto unknown = runShapetf({"import", "slicer", two, "--name", "CT-Nope", "-o", dir + "/nope.iv"});
  CHECK(unknown.exitCode == 2);
  CHECK_THAT(unknown.err, Contains("has no preset \"CT-Nope\" (it has CT-Box, MR-Ramp)"));
  CHECK_FALSE(std::filesystem::exists(dir + "/nope.iv"));
  const auto ambiguous = runShapetf({"import", "slicer", two, "-o", dir + "/which.iv"});
  CHECK(ambiguous.exitCode == 2);
  CHECK_THAT(ambiguous.err, Contains("holds 2 presets"));
  // --all with one bad preset writes none of the good ones either.
  const std::string mixed = writeFile(dir, "mixed.xml",
                                      "<MRML><VolumeProperty name='Good' scalarOpacity='4 0 0 1 1' colorTransfer='4 0 0 0 0'/>"
                                      "<VolumeProperty name='Bad' scalarOpacity='4 0 0 1 7' colorTransfer='4 0 0 0 0'/></MRML>");
  const auto m = runShapetf({"import", "slicer", mixed, "--all", "-o", dir + "/mixed"});
  CHECK(m.exitCode == 2);
  CHECK_THAT(m.err, Contains("preset \"Bad\": opacity of point 1 (at 1) is 7"));
  CHECK_FALSE(std::filesystem::exists(dir + "/mixed"));
}

TEST_CASE("shapetf export writes Slicer .vp and XML, ParaView JSON and a VTK script", "[interop][cli]") {
  const std::string dir = shapetf::test::makeTempDir("export");
  const std::string tf = shapetf::test::ctaPath(1);
  for (const char* out : {"cta.vp", "cta.xml", "cta.json", "cta.py"}) {
    const std::string ext = std::filesystem::path(out).extension().string();
    const char* format = ext == ".json" ? "paraview" : ext == ".py" ? "vtk" : "slicer";
    const auto r = runShapetf({"export", "--format", format, tf, "-o", dir + "/" + out, "--name", "CTA one"});
    INFO(out << ": " << r.err);
    REQUIRE(r.exitCode == 0);
  }
  // CTA_1: the vessel trapezoid [0.2801, 0.2894, 0.3005, 0.3051] h 0.2274 and the bone ramp
  // [0.4662, 0.5451] h 1 over -1024 .. 3072 HU: 8 points, lowerLeft of the vessel at 123.29 HU.
  const auto vp = shapetf::readSlicerPresets(dir + "/cta.vp");
  REQUIRE(vp[0].opacity.size() == 8);
  CHECK(vp[0].opacity[1].x == Approx(-1024 + 0.2801 * 4096).margin(1e-3));
  CHECK(vp[0].opacity[2].alpha == Approx(0.2274));
  CHECK(vp[0].opacity[6].x == Approx(-1024 + 0.5451 * 4096).margin(1e-3));
  const auto xml = shapetf::readSlicerPresets(dir + "/cta.xml");
  CHECK(xml[0].name == "CTA one");
  CHECK(xml[0].opacity.size() == 8);
  const auto json = shapetf::readParaviewPresets(dir + "/cta.json");
  CHECK(json[0].name == "CTA one");
  CHECK(json[0].opacity.size() == 8);
  CHECK(json[0].colors.size() == xml[0].colors.size());
  const std::string py = shapetf::test::readTextFile(dir + "/cta.py");
  CHECK_THAT(py, Contains("NAME = \"CTA one\""));
  CHECK_THAT(py, Contains("def build():"));
  CHECK_THAT(py, Contains("(3072, 1),"));

  const auto bad = runShapetf({"export", "--format", "blender", tf, "-o", dir + "/x"});
  CHECK(bad.exitCode == 2);
  CHECK_THAT(bad.err, Contains("\"blender\" is not slicer, paraview or vtk"));
  CHECK_FALSE(std::filesystem::exists(dir + "/x"));
}

TEST_CASE("SoPCA trains on the CT presets that are one ramp on a common range", "[interop][cli][pca][data]") {
  const std::string xml = shapetf::test::dataPath("presets/slicer-presets.xml");
  shapetf::test::requireDataOrSkip(xml);
  const std::string dir = shapetf::test::makeTempDir("preset-pca");
  const auto r = runShapetf({"import", "slicer", xml, "--all", "--range", "-1024", "3071", "--tolerance", "0.02",
                             "-o", dir + "/presets"});
  REQUIRE(r.exitCode == 0);
  std::vector<std::string> ramps;
  for (const char* name : {"CT-Bone", "CT-Bones", "CT-Cardiac2", "CT-Cropped-Volume-Bone", "CT-MIP", "CT-Soft-Tissue",
                           "CT-X-ray"}) {
    const std::string path = dir + "/presets/" + name + ".iv";
    SoTFParams1D* params = shapetf::test::loadTransferFunction(path);
    REQUIRE(params);
    INFO(name);
    CHECK(params->dataRange.getValue() == SbVec2f(-1024.0f, 3071.0f));
    REQUIRE(params->getNumTrapezoids() == 1);
    CHECK(params->getTrapezoid(0)->isSimple.getValue());
    params->unref();
    ramps.push_back(path);
  }
  // CT-MIP is exact: its ramp starts at -637.62 HU and is opaque from 700 HU.
  SoTFParams1D* mip = shapetf::test::loadTransferFunction(dir + "/presets/CT-MIP.iv");
  REQUIRE(mip);
  const auto tf = mip->toModel();
  mip->unref();
  CHECK(tf.toDataValue(tf.trapezoids[0].lowerLeft) == Approx(-637.62).margin(0.01));
  CHECK(tf.toDataValue(tf.trapezoids[0].upperLeft) == Approx(700.0).margin(0.01));
  std::vector<std::string> args{"pca", "train"};
  args.insert(args.end(), ramps.begin(), ramps.end());
  args.insert(args.end(), {"-o", dir + "/model.iv", "--json"});
  const auto train = runShapetf(args);
  REQUIRE(train.exitCode == 0);
  CHECK_THAT(train.out, Contains("\"numTFs\": 7"));
  CHECK_THAT(train.out, Contains("\"percentages\": [91."));
}
