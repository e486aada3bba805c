#include "Command.h"

#include <ShapeTF/core/AtomicFile.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <map>
#include <filesystem>
#include <string>
#include <system_error>

namespace shapetf::cli {
namespace {

const char* kImportHelp =
    "usage: shapetf import slicer|paraview FILE [--name NAME | --all | --list] -o OUT.iv|DIR\n"
    "                      [--tolerance T] [--max-primitives N] [--bits N] [--range MIN MAX]\n"
    "                      [--tissue PRESET=NAME ...]\n"
    "\n"
    "Turns volume-rendering presets into TF files (an SoTFParams1D of trapezoids and ramps whose\n"
    "maximum fits the preset's opacity, docs/interop.md). FILE is 3D Slicer's presets XML (or any\n"
    "XML with VolumeProperty elements, or a .vp file) for `slicer`, a ParaView preset JSON for\n"
    "`paraview`.\n"
    "  --name NAME         import the preset NAME into the file OUT.iv\n"
    "  --all               import every preset into the folder DIR (made if missing), one NAME.iv each\n"
    "  --list              print the names of the presets and exit\n"
    "  -o OUT              output file (--name, or a file of one preset) or folder (--all)\n"
    "  --tolerance T       largest opacity error of the fit, in (0.000001, 0.5) (default 1/255)\n"
    "  --max-primitives N  most primitives per preset, in [1, 256] (default 128)\n"
    "  --bits N            bitsUsed of the TF and grid of the fit, in [1, 16] (default 12)\n"
    "  --range MIN MAX     data range of the TFs (default: each preset's own, from its first to its\n"
    "                      last point); presets are cut to it or extended by their end values\n"
    "  --tissue PRESET=NAME  name every primitive of PRESET as tissue NAME (SoTrapezoid.tissue, letters,\n"
    "                      digits, '-', '_'); repeatable; a PRESET that is not imported is an error\n"
    "Prints a table per preset: primitives (and a lower bound for the fit's candidates), whether the\n"
    "fit is exact, largest and mean opacity error\n"
    "and largest colour error of the 2^bits-entry LUT against the preset. The preset's `shade` sets\n"
    "SoVolumeSlicer.shading in the file. Exit 0 when every preset is within the tolerance, 1 when\n"
    "one is not (its file is still written, the best fit within the limit), 2 on bad input (no\n"
    "file written).\n";

double parseDouble(const std::string& option, const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size()) throw UsageError{option + " \"" + text + "\" is not a number"};
  return v;
}

int parseInt(const std::string& option, const std::string& text, int lo, int hi) {
  size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || v < lo || v > hi) {
    throw UsageError{option + " \"" + text + "\" is not a whole number in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]"};
  }
  return v;
}

// A file name from a preset name: letters, digits, '-', '_' and '.' kept, anything else '_'.
std::string fileStem(const std::string& name) {
  std::string out;
  for (char c : name) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  if (out.empty() || out[0] == '.') out = "preset" + out;
  return out;
}

std::string formatError(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.5f", v);
  return s;
}

std::string presetIvText(const shapetf::VolumePropertyPreset& preset, const shapetf::PresetImport& imported,
                         const std::string& source) {
  SoSeparator* root = new SoSeparator;
  root->ref();
  auto* params = new SoTFParams1D;
  params->setFromModel(imported.tf);
  root->addChild(params);
  auto* slicer = new SoVolumeSlicer;
  slicer->shading.setValue(preset.shading.shade);
  root->addChild(slicer);
  std::string text = ShapeTF::writeIvString(root);
  root->unref();
  const auto& r = imported.report;
  char header[1024];
  std::snprintf(header, sizeof header,
                "# %s, imported from %s by `shapetf import`: %d primitives (%s), largest opacity error %s,\n"
                "# mean %s, largest colour error %s (%s colours). Shading: shade %d (SoVolumeSlicer.shading);\n"
                "# ambient %g, diffuse %g, specular %g, specularPower %g have no field here (docs/interop.md).\n",
                preset.name.c_str(), std::filesystem::path(source).filename().string().c_str(), r.primitives,
                r.exact ? "exact" : (r.withinTolerance ? "fitted within tolerance" : "NOT within tolerance"),
                formatError(r.maxOpacityError).c_str(), formatError(r.meanOpacityError).c_str(),
                formatError(r.maxColorError).c_str(), r.perPrimitiveColors ? "per-primitive" : "global colourbar",
                preset.shading.shade ? 1 : 0, preset.shading.ambient, preset.shading.diffuse, preset.shading.specular,
                preset.shading.specularPower);
  const size_t firstLine = text.find('\n');
  text.insert(firstLine == std::string::npos ? text.size() : firstLine + 1, std::string("\n") + header);
  return text;
}

std::vector<shapetf::VolumePropertyPreset> readPresets(const std::string& format, const std::string& file) {
  try {
    if (format == "slicer") return shapetf::readSlicerPresets(file);
    if (format == "paraview") return shapetf::readParaviewPresets(file);
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  throw UsageError{"format \"" + format + "\" is not slicer or paraview"};
}

} // namespace

int runImport(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kImportHelp, stdout);
    return kExitOk;
  }
  std::string format, file, name, out;
  bool all = false, list = false;
  shapetf::PresetImportOptions options;
  std::map<std::string, std::string> tissues; // preset name -> tissue name, from --tissue
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--name") name = value();
    else if (a == "--all") all = true;
    else if (a == "--list") list = true;
    else if (a == "-o") out = value();
    else if (a == "--tolerance") options.fit.tolerance = parseDouble(a, value());
    else if (a == "--max-primitives") options.fit.maxPrimitives = parseInt(a, value(), 1, 256);
    else if (a == "--bits") options.bitsUsed = parseInt(a, value(), 1, 16);
    else if (a == "--tissue") {
      const std::string& pair = value();
      const size_t eq = pair.find('=');
      const std::string preset = eq == std::string::npos ? "" : pair.substr(0, eq);
      const std::string tissue = eq == std::string::npos ? "" : pair.substr(eq + 1);
      const bool validName = !tissue.empty() && std::all_of(tissue.begin(), tissue.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
      });
      if (preset.empty() || !validName) {
        throw UsageError{"--tissue \"" + pair + "\": expects PRESET=NAME, NAME of letters, digits, '-' or '_'"};
      }
      tissues[preset] = tissue;
    }
    else if (a == "--range") {
      options.rangeMin = parseDouble(a, value());
      options.rangeMax = parseDouble(a, value());
      if (!(std::isfinite(options.rangeMin) && std::isfinite(options.rangeMax) && options.rangeMin < options.rangeMax)) {
        throw UsageError{"--range needs two finite numbers MIN < MAX"};
      }
    }
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf import --help)"};
    else if (format.empty()) format = a;
    else if (file.empty()) file = a;
    else throw UsageError{"one preset file only, got \"" + file + "\" and \"" + a + "\""};
  }
  if (format.empty() || file.empty()) throw UsageError{"expects a format and a file (see shapetf import --help)"};
  if (!(options.fit.tolerance > 1e-6 && options.fit.tolerance < 0.5)) {
    throw UsageError{"--tolerance must lie in (0.000001, 0.5)"};
  }
  if (all && !name.empty()) throw UsageError{"--name and --all exclude each other"};
  const auto presets = readPresets(format, file);
  if (list) {
    for (const auto& p : presets) std::printf("%s\n", p.name.c_str());
    return kExitOk;
  }
  if (out.empty()) throw UsageError{"no output given (-o OUT.iv, or -o DIR with --all)"};

  std::vector<const shapetf::VolumePropertyPreset*> chosen;
  try {
    if (all) {
      for (const auto& p : presets) chosen.push_back(&p);
    } else if (!name.empty()) {
      chosen.push_back(&shapetf::findPreset(presets, name, file));
    } else if (presets.size() == 1) {
      chosen.push_back(&presets[0]);
    } else {
      throw UsageError{file + ": holds " + std::to_string(presets.size()) +
                       " presets: choose one with --name (see --list) or all with --all"};
    }
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }

  for (const auto& entry : tissues) {
    const std::string& preset = entry.first; // a plain name: C++17 lambdas cannot capture bindings
    const bool imported = std::any_of(chosen.begin(), chosen.end(), [&](const auto* p) { return p->name == preset; });
    if (!imported) throw UsageError{file + ": --tissue names preset \"" + preset + "\", which is not imported"};
  }

  // Fit everything before writing anything, so that bad input leaves no file behind.
  std::vector<std::pair<std::string, std::string>> files;
  bool allWithin = true;
  std::printf("| preset | primitives | lower bound | fit | max opacity error | mean opacity error | max colour error | colours |\n"
              "|---|---|---|---|---|---|---|---|\n");
  for (const auto* p : chosen) {
    shapetf::PresetImport imported;
    try {
      imported = shapetf::importPreset(*p, options);
    } catch (const shapetf::Error& e) {
      throw UsageError{file + ": " + e.what()};
    }
    const auto tissue = tissues.find(p->name);
    if (tissue != tissues.end()) {
      for (auto& t : imported.tf.trapezoids) t.tissue = tissue->second;
    }
    for (const auto& w : p->warnings) std::fprintf(stderr, "shapetf import: warning: %s\n", w.c_str());
    const auto& r = imported.report;
    allWithin = allWithin && r.withinTolerance;
    std::printf("| %s | %d | %d | %s | %s | %s | %s | %s |\n", p->name.c_str(), r.primitives, r.lowerBound,
                r.exact ? "exact" : (r.withinTolerance ? "within tolerance" : "**over tolerance**"),
                formatError(r.maxOpacityError).c_str(), formatError(r.meanOpacityError).c_str(),
                formatError(r.maxColorError).c_str(), r.perPrimitiveColors ? "per primitive" : "colourbar");
    if (!r.withinTolerance) {
      std::fprintf(stderr, "shapetf import: warning: %s, preset \"%s\": %d primitives leave an opacity error of %s "
                   "(tolerance %s); raise --max-primitives or --tolerance\n",
                   file.c_str(), p->name.c_str(), r.primitives, formatError(r.maxOpacityError).c_str(),
                   formatError(options.fit.tolerance).c_str());
    }
    const std::string target = all ? (std::filesystem::path(out) / (fileStem(p->name) + ".iv")).string() : out;
    files.emplace_back(target, presetIvText(*p, imported, file));
  }
  if (all) {
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw UsageError{out + ": cannot make the folder (" + ec.message() + ")"};
  }
  for (const auto& [path, text] : files) {
    try {
      shapetf::writeFileAtomically(path, text);
    } catch (const shapetf::Error& e) {
      throw UsageError{e.what()};
    }
  }
  return allWithin ? kExitOk : kExitFound;
}

} // namespace shapetf::cli
