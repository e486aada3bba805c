// Reading and writing Slicer (.xml, .vp) and ParaView (.json) presets, and every kind of bad input.
#include <catch2/catch.hpp>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/io/VtkScriptWriter.h>

#include <string>

using Catch::Matchers::Contains;
using shapetf::parseParaviewPresets;
using shapetf::parseSlicerPresets;

namespace {

std::string volumeProperty(const std::string& name, const std::string& opacity, const std::string& colors) {
  return "<MRML>\n  <VolumeProperty name=\"" + name + "\" shade=\"1\" ambient=\"0.1\" diffuse=\"0.9\" specular=\"0.2\""
         " specularPower=\"10\" gradientOpacity=\"4 0 1 255 1\" scalarOpacity=\"" + opacity + "\" colorTransfer=\"" +
         colors + "\"/>\n</MRML>\n";
}

// The message of the shapetf::Error that `f` throws (fails the test when it does not throw).
template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const shapetf::Error& e) {
    return e.what();
  }
  FAIL("no shapetf::Error thrown");
  return {};
}

} // namespace

TEST_CASE("a Slicer VolumeProperty is read with its points and shading", "[interop][slicer]") {
  const auto presets = parseSlicerPresets(
      volumeProperty("CT-Test", "6 -1000 0 100 0.5 3000 1", "8 -1000 0 0 0 3000 1 0.5 0.25"), "t.xml");
  REQUIRE(presets.size() == 1);
  const auto& p = presets[0];
  CHECK(p.name == "CT-Test");
  REQUIRE(p.opacity.size() == 3);
  CHECK(p.opacity[1].x == 100.0);
  CHECK(p.opacity[1].alpha == 0.5);
  REQUIRE(p.colors.size() == 2);
  CHECK(p.colors[1].g == 0.5);
  CHECK(p.colors[1].b == 0.25);
  CHECK(p.shading.shade);
  CHECK(p.shading.ambient == 0.1);
  CHECK(p.shading.diffuse == 0.9);
  CHECK(p.shading.specularPower == 10.0);
  CHECK(p.gradientOpacity.size() == 2);
}

TEST_CASE("Slicer XML and .vp written are read back to the same preset", "[interop][slicer]") {
  auto p = parseSlicerPresets(volumeProperty("A", "4 -3024 0 3071 0.123456789012345", "4 0 0.1 0.2 0.3"), "t.xml")[0];
  p.name = "A&B \"q\" <c>";
  const auto xml = parseSlicerPresets(shapetf::writeSlicerPresetXml({p}), "back.xml");
  REQUIRE(xml.size() == 1);
  CHECK(xml[0].name == "A&B \"q\" <c>");
  CHECK(xml[0].opacity[1].alpha == p.opacity[1].alpha);
  CHECK(xml[0].colors[0].b == p.colors[0].b);
  const auto vp = parseSlicerPresets(shapetf::writeSlicerVp(p), "/some/dir/Mine.vp");
  REQUIRE(vp.size() == 1);
  CHECK(vp[0].name == "Mine");
  CHECK(vp[0].opacity[1].x == 3071.0);
  CHECK(vp[0].opacity[1].alpha == p.opacity[1].alpha);
  CHECK(vp[0].shading.diffuse == 0.9);
  CHECK(vp[0].shading.ambient == 0.1);
}

TEST_CASE("bad Slicer presets are refused naming file, preset and value", "[interop][slicer][errors]") {
  CHECK_THAT(errorOf([] { parseSlicerPresets("<MRML><VolumeProperty name=\"x\"", "bad.xml"); }),
             Contains("bad.xml line 1: malformed XML"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P1", "6 0 0 1 1", "4 0 0 0 0"), "f.xml"); }),
             Contains("f.xml, preset \"P1\": scalarOpacity says 6 values but has 4"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P2", "3 0 0 1", "4 0 0 0 0"), "f.xml"); }),
             Contains("preset \"P2\": scalarOpacity has 3 values, not a multiple of 2"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P3", "4 10 0 5 1", "4 0 0 0 0"), "f.xml"); }),
             Contains("preset \"P3\": opacity point 1 at 5 lies left of point 0 at 10"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P4", "4 0 0 5 1.5", "4 0 0 0 0"), "f.xml"); }),
             Contains("preset \"P4\": opacity of point 1 (at 5) is 1.5, outside [0, 1]"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P5", "4 0 0 5 1", "4 0 0 2 0"), "f.xml"); }),
             Contains("preset \"P5\": green of colour point 0 (at 0) is 2"));
  CHECK_THAT(errorOf([] { parseSlicerPresets(volumeProperty("P6", "4 0 0 5 1x", "4 0 0 0 0"), "f.xml"); }),
             Contains("preset \"P6\": scalarOpacity value 4 has \"1x\", which is not a number"));
  CHECK_THAT(errorOf([] { parseSlicerPresets("<MRML><Other/></MRML>", "none.xml"); }),
             Contains("none.xml: holds no VolumeProperty element"));
  CHECK_THAT(errorOf([] { parseSlicerPresets("1\n1\n0.9\n", "short.vp"); }), Contains("this one has 3"));
  const auto presets = parseSlicerPresets(volumeProperty("Only", "4 0 0 1 1", "4 0 0 0 0"), "f.xml");
  CHECK_THAT(errorOf([&] { shapetf::findPreset(presets, "Missing", "f.xml"); }),
             Contains("f.xml: has no preset \"Missing\" (it has Only)"));
}

TEST_CASE("a ParaView preset JSON is read and written back", "[interop][paraview]") {
  const std::string text = R"([{"ColorSpace": "RGB", "Name": "PV",
      "RGBPoints": [0, 0, 0, 0, 100, 1, 0.5, 0],
      "Points": [0, 0, 0.5, 0, 50, 0.25, 0.5, 0, 100, 1, 0.5, 0]}])";
  const auto p = parseParaviewPresets(text, "pv.json");
  REQUIRE(p.size() == 1);
  CHECK(p[0].name == "PV");
  REQUIRE(p[0].opacity.size() == 3);
  CHECK(p[0].opacity[1].alpha == 0.25);
  CHECK(p[0].colors[1].g == 0.5);
  CHECK(p[0].warnings.empty());
  const auto back = parseParaviewPresets(shapetf::writeParaviewPresets(p), "back.json");
  REQUIRE(back.size() == 1);
  CHECK(back[0].opacity[2].x == 100.0);
  CHECK(back[0].colors[1].r == 1.0);

  const auto curved = parseParaviewPresets(
      R"({"Name": "C", "ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 0], "Points": [0, 0, 0.3, 0, 1, 1, 0.5, 0]})", "c.json");
  CHECK(curved[0].warnings.size() == 2);
}

TEST_CASE("bad ParaView presets are refused naming file, preset and value", "[interop][paraview][errors]") {
  CHECK_THAT(errorOf([] { parseParaviewPresets("[{\"Name\": ", "bad.json"); }), Contains("bad.json: malformed JSON"));
  CHECK_THAT(errorOf([] { parseParaviewPresets(R"([{"Name": "N", "RGBPoints": [0,0,0,0]}])", "f.json"); }),
             Contains("f.json, preset \"N\": has no \"Points\" member"));
  CHECK_THAT(errorOf([] { parseParaviewPresets(R"([{"Name": "N", "RGBPoints": [0,0,0], "Points": []}])", "f.json"); }),
             Contains("\"RGBPoints\" has 3 numbers, not a multiple of 4"));
  CHECK_THAT(errorOf([] {
               parseParaviewPresets(R"([{"Name": "N", "RGBPoints": [0,0,"x",0], "Points": [0,0,0.5,0]}])", "f.json");
             }),
             Contains("\"RGBPoints\" entry 2 is \"x\", not a number"));
  CHECK_THAT(errorOf([] {
               parseParaviewPresets(R"([{"Name": "N", "RGBPoints": [0,0,0,0], "Points": [5,0,0.5,0, 1,2,0.5,0]}])",
                                    "f.json");
             }),
             Contains("preset \"N\": opacity point 1 at 1 lies left of point 0 at 5"));
  CHECK_THAT(errorOf([] { parseParaviewPresets("[]", "e.json"); }), Contains("e.json: holds no preset"));
  CHECK_THAT(errorOf([] { parseParaviewPresets("[3]", "n.json"); }), Contains("n.json: entry 0 is not a JSON object"));
}

TEST_CASE("names that are not UTF-8 are written as valid JSON and Python", "[interop][paraview][vtk]") {
  auto p = parseSlicerPresets(volumeProperty("A", "4 0 0 1 1", "4 0 0 0 0"), "t.xml")[0];
  p.name = "CT-\xb7\x9a" "ed";
  const auto back = parseParaviewPresets(shapetf::writeParaviewPresets({p}), "back.json");
  REQUIRE(back.size() == 1);
  CHECK(back[0].name == "CT-\xef\xbf\xbd\xef\xbf\xbd" "ed"); // two U+FFFD
  CHECK_THAT(shapetf::writeVtkScript(p), Catch::Matchers::Contains("NAME = \"CT-??ed\""));
  p.name = "Kn\xc3\xb6" "chel \"1\"";
  CHECK_THAT(shapetf::writeVtkScript(p), Catch::Matchers::Contains("NAME = \"Kn\xc3\xb6" "chel \\\"1\\\"\""));
}
