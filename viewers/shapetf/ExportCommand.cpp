#include "Command.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/io/VtkScriptWriter.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace shapetf::cli {
namespace {

const char* kExportHelp =
    "usage: shapetf export --format slicer|paraview|vtk TF.iv -o OUT [--name NAME]\n"
    "                      [--color-tolerance T]\n"
    "\n"
    "Writes the first SoTFParams1D of TF.iv as a preset other programs read (docs/interop.md):\n"
    "  slicer    3D Slicer's volume property: the nine-line .vp file when OUT ends in .vp (File >\n"
    "            Add Data), else an XML document with one VolumeProperty element, as presets.xml\n"
    "  paraview  ParaView's preset JSON (RGBPoints, Points, ColorSpace, Name), for Import Presets\n"
    "  vtk       a Python module whose build() makes vtkColorTransferFunction + vtkPiecewiseFunction\n"
    "The opacity points are the exact breakpoints of the maximum of the primitives, so VTK's\n"
    "piecewise function equals the LUT's opacity up to float rounding; colours are the LUT's,\n"
    "simplified to within the colour tolerance (default 0.5/255) in every channel.\n"
    "  --name NAME           preset name (default: the file's stem)\n"
    "  --color-tolerance T   in [0, 0.5]\n"
    "Shading: `shade` is the SoVolumeSlicer.shading of TF.iv's first SoVolumeSlicer (off without\n"
    "one); ambient, diffuse, specular and specularPower are ShapeTF's renderer constants.\n";

} // namespace

int runExport(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kExportHelp, stdout);
    return kExitOk;
  }
  std::string format, file, out, name;
  double colorTolerance = 0.5 / 255.0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--format") format = value();
    else if (a == "-o") out = value();
    else if (a == "--name") name = value();
    else if (a == "--color-tolerance") {
      const std::string& t = value();
      size_t used = 0;
      try {
        colorTolerance = std::stod(t, &used);
      } catch (...) {
        used = 0;
      }
      if (used != t.size() || !(colorTolerance >= 0.0 && colorTolerance <= 0.5)) {
        throw UsageError{"--color-tolerance \"" + t + "\" is not a number in [0, 0.5]"};
      }
    } else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf export --help)"};
    else if (file.empty()) file = a;
    else throw UsageError{"one TF file only, got \"" + file + "\" and \"" + a + "\""};
  }
  if (format != "slicer" && format != "paraview" && format != "vtk") {
    throw UsageError{"--format " + (format.empty() ? std::string("is missing") : "\"" + format + "\" is not") +
                     " slicer, paraview or vtk"};
  }
  if (file.empty()) throw UsageError{"no TF file given (see shapetf export --help)"};
  if (out.empty()) throw UsageError{"no output given (-o OUT)"};
  if (name.empty()) name = std::filesystem::path(file).stem().string();

  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(file, &error);
  if (!root) throw UsageError{error};
  root->ref();
  SoNode* found = ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId());
  if (!found) {
    root->unref();
    throw UsageError{file + ": holds no SoTFParams1D node"};
  }
  std::vector<std::string> problems;
  const shapetf::TransferFunction tf = static_cast<SoTFParams1D*>(found)->toModel(&problems);
  shapetf::PresetShading shading;
  const shapetf::ShadingParameters renderer;
  // The renderer's constants are floats; written as the decimals they were given as.
  auto decimal = [](float v) { return std::round(static_cast<double>(v) * 1e6) / 1e6; };
  shading.ambient = decimal(renderer.ambient);
  shading.diffuse = decimal(renderer.diffuse);
  shading.specular = decimal(renderer.specular);
  shading.specularPower = decimal(renderer.shininess);
  if (SoNode* s = ShapeTF::findFirstNode(root, SoVolumeSlicer::getClassTypeId())) {
    shading.shade = static_cast<SoVolumeSlicer*>(s)->shading.getValue() != FALSE;
  }
  root->unref();
  for (const auto& p : problems) std::fprintf(stderr, "shapetf export: warning: %s: %s\n", file.c_str(), p.c_str());

  std::string text;
  try {
    const shapetf::VolumePropertyPreset preset = shapetf::exportPreset(tf, name, shading, colorTolerance);
    if (format == "slicer") {
      text = std::filesystem::path(out).extension() == ".vp" ? shapetf::writeSlicerVp(preset)
                                                              : shapetf::writeSlicerPresetXml({preset});
    } else if (format == "paraview") {
      text = shapetf::writeParaviewPresets({preset});
    } else {
      text = shapetf::writeVtkScript(preset);
    }
    shapetf::writeFileAtomically(out, text);
    std::printf("%s: %zu opacity points, %zu colour points -> %s\n", file.c_str(), preset.opacity.size(),
                preset.colors.size(), out.c_str());
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  return kExitOk;
}

} // namespace shapetf::cli
