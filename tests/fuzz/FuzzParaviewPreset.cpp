// Fuzz harness: any bytes read as a ParaView preset JSON; every preset read is then
// imported (fit with a small grid and limit, to keep each input fast), exported and written in
// every format, as `shapetf import` and `export` would. Bad input must end in shapetf::Error.
#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/ParaviewPresetFile.h>
#include <ShapeTF/io/PresetConversion.h>
#include <ShapeTF/io/SlicerPresetFile.h>
#include <ShapeTF/io/VtkScriptWriter.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto presets = shapetf::parseParaviewPresets(text, "fuzz.json");
    shapetf::PresetImportOptions options;
    options.bitsUsed = 8;
    options.fit.maxPrimitives = 8;
    for (const auto& p : presets) {
      const auto imported = shapetf::importPreset(p, options);
      const auto back = shapetf::exportPreset(imported.tf, p.name, p.shading);
      (void)shapetf::writeSlicerPresetXml({back});
      (void)shapetf::writeSlicerVp(back);
      (void)shapetf::writeParaviewPresets({back});
      (void)shapetf::writeVtkScript(back);
    }
  } catch (const shapetf::Error&) {
  }
  return 0;
}
