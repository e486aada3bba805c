#pragma once
// Shared by the preset harnesses (Slicer, ParaView): every preset the parser read is imported
// (fit with a small grid and limit, to keep each input fast), exported and written in every
// format, as `shapetf import` and `export` would. Bad input must end in shapetf::Error: anything
// else (a crash, a sanitizer report, another exception) is a finding.
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/io/VtkScriptWriter.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace shapetf::fuzz {

/// `parse(text)` reads the fuzz input as presets; each is then carried through import and export.
template <class Parse>
void importAndExportPresets(const std::uint8_t* data, std::size_t size, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<VolumePropertyPreset> presets = parse(text);
    PresetImportOptions options;
    options.bitsUsed = 8;
    options.fit.maxPrimitives = 8;
    for (const auto& p : presets) {
      const auto imported = importPreset(p, options);
      const auto back = exportPreset(imported.tf, p.name, p.shading);
      (void)writeSlicerPresetXml({back});
      (void)writeSlicerVp(back);
      (void)writeParaviewPresets({back});
      (void)writeVtkScript(back);
    }
  } catch (const shapetf::Error&) {
  }
}

} // namespace shapetf::fuzz
