#include "Command.h"

#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>

namespace shapetf::cli {
namespace {

const char* kCheckHelp =
    "usage: shapetf check TF.iv\n"
    "\n"
    "Checks the first SoTFParams1D in TF.iv against the restrictions of the TF model:\n"
    "0 <= lowerLeft <= upperLeft <= upperRight <= lowerRight <= 1, 0 <= height <= 1, a ramp\n"
    "(isSimple) has upperRight = lowerRight = 1, the global colourbar's positions ascend in [0, 1]\n"
    "with one colour each, dataRange is finite with min < max, bitsUsed is in [1, 16].\n"
    "Prints each violation; exits 0 when there is none, 1 when there is one, 2 on bad input.\n"
    "A 2D TF file (SoTFParams2D) is checked on both axes: the value axis as above, the gradient axis\n"
    "0 <= gradientLowerLeft <= gradientUpperLeft <= gradientUpperRight <= gradientLowerRight <= 1\n"
    "(a gradient ramp ends at 1), and gradientRange finite with 0 <= min < max.\n";

// The 2D form: every problem SoTFParams2D::check() finds (the ones its readFile() refuses).
int check2D(const std::string& file) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(file, &error);
  if (!root) throw UsageError{error};
  root->ref();
  auto* params = static_cast<SoTFParams2D*>(ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId()));
  const std::vector<std::string> problems = params->check();
  const int count = params->getNumTrapezoids();
  root->unref();
  for (const auto& p : problems) std::printf("%s: %s\n", file.c_str(), p.c_str());
  if (!problems.empty()) return kExitFound;
  std::printf("%s: valid (%d 2D primitives)\n", file.c_str(), count);
  return kExitOk;
}

} // namespace

int runCheck(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kCheckHelp, stdout);
    return kExitOk;
  }
  if (args.size() != 1 || args[0].empty() || args[0][0] == '-') {
    throw UsageError{"expects exactly one TF file (see shapetf check --help)"};
  }
  const std::string& file = args[0];
  if (holds2DTransferFunction(file)) return check2D(file);
  SoTFParams1D* params = loadTransferFunction(file);
  std::vector<std::string> problems;
  const shapetf::TransferFunction tf = params->toModel(&problems);
  params->unref();
  for (const auto& p : shapetf::checkColorBar(tf.globalColors)) problems.push_back(p);
  for (size_t i = 0; i < tf.trapezoids.size(); ++i) {
    for (const auto& v : shapetf::checkTrapezoid(tf.trapezoids[i])) {
      problems.push_back("trapezoid " + std::to_string(i) + ": " + v.message);
    }
  }
  for (const auto& p : problems) std::printf("%s: %s\n", file.c_str(), p.c_str());
  if (problems.empty()) {
    std::printf("%s: valid (%zu trapezoids)\n", file.c_str(), tf.trapezoids.size());
    return kExitOk;
  }
  return kExitFound;
}

} // namespace shapetf::cli
