#include "Command.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace shapetf::cli {
namespace {

const char* kConvertHelp =
    "usage: shapetf convert --to 2d IN.iv -o OUT.iv [--gradient-range MIN MAX]\n"
    "\n"
    "Writes the first SoTFParams1D of IN.iv as a 2D transfer function (SoTFParams2D over value x\n"
    "gradient magnitude) to OUT.iv, losslessly: every trapezoid becomes an SoTrapezoid2D with the\n"
    "same value fields (positions, height, ramp flag, colours, tissue, flags) and the full gradient\n"
    "range (0, 0, 1, 1), so each row of its 2D lookup table is the 1D table; colourbar, dataRange,\n"
    "bitsUsed and units are kept. A 1D file with broken restrictions is refused (see shapetf check).\n"
    "  --to 2d          the target (2d is the only one)\n"
    "  -o FILE          the file to write (required; written atomically)\n"
    "  --gradient-range MIN MAX   gradientRange in HU/mm, finite, 0 <= MIN < MAX (default 0 1000)\n";

float parseFloat(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw UsageError{option + " \"" + text + "\" is not a number"};
  return static_cast<float>(v);
}

} // namespace

int runConvert(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kConvertHelp, stdout);
    return kExitOk;
  }
  std::string input, output, target;
  float gradientMin = shapetf::kDefaultGradientMin, gradientMax = shapetf::kDefaultGradientMax;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--to") {
      target = value();
    } else if (a == "-o") {
      output = value();
    } else if (a == "--gradient-range") {
      gradientMin = parseFloat(a, value());
      gradientMax = parseFloat(a, value());
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option \"" + a + "\" (see shapetf convert --help)"};
    } else if (input.empty()) {
      input = a;
    } else {
      throw UsageError{"one input file only, got \"" + input + "\" and \"" + a + "\""};
    }
  }
  if (target.empty()) throw UsageError{"no target given (--to 2d)"};
  if (target != "2d") throw UsageError{"--to \"" + target + "\" is not a known target (2d)"};
  if (input.empty()) throw UsageError{"no input file given (see shapetf convert --help)"};
  if (output.empty()) throw UsageError{"no output file given (-o OUT.iv)"};
  const std::string range = shapetf::checkGradientRange(gradientMin, gradientMax);
  if (!range.empty()) throw UsageError{"--gradient-range: " + range};

  SoTFParams1D* params = loadTransferFunction(input);
  std::vector<std::string> problems;
  const shapetf::TransferFunction tf = params->toModel(&problems);
  for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
    const auto violations = shapetf::checkTrapezoid(tf.trapezoids[i]);
    if (!violations.empty()) {
      problems.push_back("trapezoid " + std::to_string(i) + ": " + shapetf::describeViolations(violations));
    }
  }
  const int units = params->units.getValue();
  params->unref();
  if (!problems.empty()) {
    std::string message = input + ": not converted: ";
    for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : "") + problems[i];
    throw UsageError{message};
  }

  SoTFParams2D* out = new SoTFParams2D;
  out->ref();
  out->setFromModel(shapetf::toTransferFunction2D(tf, gradientMin, gradientMax));
  out->units.setValue(units);
  // Written out even where they equal the defaults, so the file states its ranges itself.
  out->dataRange.setValue(tf.dataMin, tf.dataMax);
  out->bitsUsed.setValue(tf.bitsUsed);
  out->gradientRange.setValue(gradientMin, gradientMax);
  out->gradientUnits.setValue(SoTFParams2D::HOUNSFIELD_PER_MM);
  std::string error;
  const bool ok = ShapeTF::writeIvFile(output, out, &error);
  out->unref();
  if (!ok) throw UsageError{error};
  std::printf("%s: %zu trapezoids as 2D primitives with the full gradient range %g .. %g HU/mm\n", output.c_str(),
              tf.trapezoids.size(), gradientMin, gradientMax);
  return kExitOk;
}

} // namespace shapetf::cli
