#include "Command.h"

#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <cstdio>
#include <string>

namespace shapetf::cli {
namespace {

const char* kLutHelp =
    "usage: shapetf lut TF.iv [--bits N] [--gradient-entries M] [--format csv|json]\n"
    "\n"
    "Prints the lookup table that SoLUT1D makes from the first SoTFParams1D in TF.iv, one row an\n"
    "entry: index, value in data units (dataRange), r, g, b, a. Entry i stands for the normalized\n"
    "position i / 2^N.\n"
    "  --bits N         table of 2^N entries, N in [1, 16] (default: the description's bitsUsed)\n"
    "  --format FORMAT  csv (default; a header line, then one line an entry) or json\n"
    "\n"
    "A 2D TF file (SoTFParams2D) gives the 2D table of SoLUT2D instead, 2^N x M entries in its order\n"
    "(index g * 2^N + v, value fastest): index, v, g, value, gradient magnitude (HU/mm, the middle\n"
    "of bin g: gradientRange[0] + (g + 0.5) / M * width), r, g, b, a.\n"
    "  --gradient-entries M  gradient entries of a 2D table, in [1, 4096] (default 256)\n";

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

int parseGradientEntries(const std::string& text) {
  size_t used = 0;
  int m = 0;
  try {
    m = std::stoi(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || m < 1 || m > shapetf::kMaxGradientEntries) {
    throw UsageError{"--gradient-entries \"" + text + "\" is not a whole number in [1, 4096]"};
  }
  return m;
}

int runLut2D(const std::string& file, const std::string& format, int bits, int gradientEntries) {
  std::string error;
  SoTFParams2D* params = SoTFParams2D::readFile(file, &error);
  if (!params) throw UsageError{error};
  SoLUT2D* engine = new SoLUT2D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.setValue(bits ? bits : params->bitsUsed.getValue());
  engine->gradientEntries.setValue(gradientEntries);
  const shapetf::Lut2D& lut = engine->getLut();
  const shapetf::TransferFunction2D tf = params->toModel();
  const int n = lut.valueEntries;
  const int m = lut.gradientEntries;
  if (format == "csv") std::printf("index,v,g,value,gradient,r,g,b,a\n");
  else std::printf("{\n  \"file\": \"%s\",\n  \"valueEntries\": %d,\n  \"gradientEntries\": %d,\n"
                   "  \"dataRange\": [%.9g, %.9g],\n  \"gradientRange\": [%.9g, %.9g],\n  \"rows\": [\n",
                   file.c_str(), n, m, tf.dataMin, tf.dataMax, tf.gradientMin, tf.gradientMax);
  for (int g = 0; g < m; ++g) {
    const double gradient = tf.gradientMin + (g + 0.5) / m * (static_cast<double>(tf.gradientMax) - tf.gradientMin);
    for (int v = 0; v < n; ++v) {
      const int i = lut.index(v, g);
      const double value = tf.dataMin + (static_cast<double>(v) / n) * (tf.dataMax - tf.dataMin);
      const auto& c = lut.colors[i];
      if (format == "csv") {
        std::printf("%d,%d,%d,%.9g,%.9g,%.6g,%.6g,%.6g,%.6g\n", i, v, g, value, gradient, c.r, c.g, c.b, lut.alpha[i]);
      } else {
        std::printf("    [%d, %d, %d, %.9g, %.9g, %.6g, %.6g, %.6g, %.6g]%s\n", i, v, g, value, gradient, c.r, c.g,
                    c.b, lut.alpha[i], i + 1 < n * m ? "," : "");
      }
    }
  }
  if (format == "json") std::printf("  ]\n}\n");
  engine->unref();
  params->unref();
  return kExitOk;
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
  int gradientEntries = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--bits" || a == "--format" || a == "--gradient-entries") {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      const std::string& value = args[++i];
      if (a == "--bits") bits = parseBits(value);
      else if (a == "--gradient-entries") gradientEntries = parseGradientEntries(value);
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

  if (holds2DTransferFunction(file)) {
    return runLut2D(file, format, bits, gradientEntries ? gradientEntries : shapetf::kDefaultGradientEntries);
  }
  if (gradientEntries) throw UsageError{"--gradient-entries: " + file + " is a 1D TF (SoTFParams1D), its table has one row"};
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
