// Fuzz harness: any bytes read as a Slicer preset file (XML or .vp); every preset read is then
// imported, exported and written in every format (PresetFuzzing.h). Bad input must end in
// shapetf::Error.
#include "PresetFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shapetf::fuzz::importAndExportPresets(data, size, [](const std::string& text) {
    return shapetf::parseSlicerPresets(text, "fuzz.xml");
  });
  return 0;
}
