#include "Command.h"

#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <cstdio>
#include <string>

namespace shapetf::cli {
namespace {

const char* kLutHelp =
    "usage: shapetf lut TF.iv [--bits N] [--format csv|json]\n"
    "\n"
    "Prints the lookup table that SoLUT1D makes from the first SoTFParams1D in TF.iv, one row an\n"
    "entry: index, value in data units (dataRange), r, g, b, a. Entry i stands for the normalized\n"
    "position i / 2^N.\n"
    "  --bits N         table of 2^N entries, N in [1, 16] (default: the description's bitsUsed)\n"
    "  --format FORMAT  csv (default; a header line, then one line an entry) or json\n";

int parseBits(const std::string& text) {
  size_t used = 0;
  int bits = 0;
  try {
    bits = std::stoi(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || bits < 1 || bits > 16) {
    throw UsageError{"--bits \"" + text + "\" is not a whole number in [1, 16]"};
  }
  return bits;
}

} // namespace

int runLut(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kLutHelp, stdout);
    return kExitOk;
  }
  std::string file;
  std::string format = "csv";
  int bits = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--bits" || a == "--format") {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      const std::string& value = args[++i];
      if (a == "--bits") bits = parseBits(value);
      else format = value;
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option \"" + a + "\" (see shapetf lut --help)"};
    } else if (file.empty()) {
      file = a;
    } else {
      throw UsageError{"one TF file only, got \"" + file + "\" and \"" + a + "\""};
    }
  }
  if (file.empty()) throw UsageError{"no TF file given (see shapetf lut --help)"};
  if (format != "csv" && format != "json") throw UsageError{"--format \"" + format + "\" is not csv or json"};

  SoTFParams1D* params = loadTransferFunction(file);
  SoLUT1D* engine = new SoLUT1D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.setValue(bits ? bits : params->bitsUsed.getValue());
  const shapetf::Lut& lut = engine->getLut();
  const shapetf::TransferFunction tf = params->toModel();
  const int n = lut.size();

  if (format == "csv") std::printf("index,value,r,g,b,a\n");
  else std::printf("{\n  \"file\": \"%s\",\n  \"entries\": %d,\n  \"dataRange\": [%.9g, %.9g],\n  \"rows\": [\n",
                   file.c_str(), n, tf.dataMin, tf.dataMax);
  for (int i = 0; i < n; ++i) {
    const double value = tf.dataMin + (static_cast<double>(i) / n) * (tf.dataMax - tf.dataMin);
    const auto& c = lut.colors[i];
    if (format == "csv") {
      std::printf("%d,%.9g,%.6g,%.6g,%.6g,%.6g\n", i, value, c.r, c.g, c.b, lut.alpha[i]);
    } else {
      std::printf("    [%d, %.9g, %.6g, %.6g, %.6g, %.6g]%s\n", i, value, c.r, c.g, c.b, lut.alpha[i],
                  i + 1 < n ? "," : "");
    }
  }
  if (format == "json") std::printf("  ]\n}\n");
  engine->unref();
  params->unref();
  return kExitOk;
}

} // namespace shapetf::cli
