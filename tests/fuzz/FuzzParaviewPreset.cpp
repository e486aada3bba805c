// Fuzz harness: any bytes read as a ParaView preset JSON; every preset read is then imported,
// exported and written in every format (PresetFuzzing.h). Bad input must end in shapetf::Error.
#include "PresetFuzzing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shapetf::fuzz::importAndExportPresets(data, size, [](const std::string& text) {
    return shapetf::parseParaviewPresets(text, "fuzz.json");
  });
  return 0;
}
