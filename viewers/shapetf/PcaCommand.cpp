#include "PcaShared.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <string>

namespace shapetf::cli {
namespace {

const char* kPcaHelp =
    "usage: shapetf pca train TF.iv... [--keep F] [--per-tissue] -o MODEL.iv [--json]\n"
    "       shapetf pca apply MODEL.iv [--slider S ...] [--tissue NAME=S ...] -o TF.iv\n"
    "       shapetf pca loo TF.iv... [--per-tissue]\n"
    "       shapetf pca expert-2d TF.iv... -d DIR [--phantom-size N]\n"
    "\n"
    "The statistical TF model (SoPCA): `train` learns it from expert TFs, `apply` turns slider\n"
    "positions into a TF, `loo` validates it leave-one-out, `expert-2d` makes 2D expert TFs from 1D\n"
    "ones with gradient bands measured on the phantom. `shapetf pca SUBCOMMAND --help` for each.\n";

const char* kTrainHelp =
    "usage: shapetf pca train TF.iv... [--keep F] [--per-tissue] -o MODEL.iv [--json]\n"
    "\n"
    "Stores the parameter vector of the first SoTFParams1D of each file in an SoPCA node (at least\n"
    "two files, all with the same number of trapezoids, valid, no two identical), fits the PCA model\n"
    "and writes the node to MODEL.iv, with the first file's description as the output template set\n"
    "to the mean's projection. Prints each component's eigenvalue, percentage of the variance and\n"
    "cumulated percentage, and how many are kept.\n"
    "  --keep F   informationPercentage, the fraction of the variance to keep, in (0, 1] (default 0.95)\n"
    "  --per-tissue  also fit one model per tissue name (SoPCA.perTissue; the files must name their\n"
    "             trapezoids consistently) and print each tissue's model\n"
    "  -o FILE    the model file to write (required)\n"
    "  --json     print the figures as JSON instead of a table\n"
    "\n"
    "2D files (SoTFParams2D, value x gradient magnitude; nine parameters per primitive) are read\n"
    "too: all files must then be 2D with the same number of primitives (1D and 2D are not mixed).\n"
    "The SoPCA is made the same way, with the first file's SoTFParams2D as its description.\n";

const char* kApplyHelp =
    "usage: shapetf pca apply MODEL.iv [--slider S ...] [--tissue NAME=S ...] -o TF.iv\n"
    "\n"
    "Reads the SoPCA in MODEL.iv, sets its sliders (one --slider per kept component, each in [0, 1],\n"
    "in order) and writes the output TF t = M + P v (heights limited to the stored range, trapezoids\n"
    "repaired to valid ones; each such change is printed) to TF.iv as an SoTFParams1D (an SoTFParams2D\n"
    "for a model of 2D TFs).\n"
    "  --tissue NAME=S  then move tissue NAME's own slider (a model trained with --per-tissue) to S\n"
    "                   in [0, 1]; only that tissue's trapezoids change. Without --slider the\n"
    "                   model file's output TF is the start.\n";

using namespace pca;

int runTrain(const std::vector<std::string>& args) {
  if (wantsHelp(args)) return std::fputs(kTrainHelp, stdout), kExitOk;
  std::vector<std::string> files;
  std::string output;
  double keep = 0.95;
  bool json = false;
  bool perTissue = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--per-tissue") perTissue = true;
    else if (a == "--keep") keep = parseNumber("--keep", optionValue(args, i));
    else if (a == "-o") output = optionValue(args, i);
    else if (a == "--json") json = true;
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf pca train --help)"};
    else files.push_back(a);
  }
  if (!(keep > 0.0 && keep <= 1.0)) throw UsageError{"--keep " + std::to_string(keep) + " is outside (0, 1]"};
  if (output.empty()) throw UsageError{"no model file given (-o MODEL.iv)"};
  if (files.size() < 2) {
    throw UsageError{"needs at least two TF files, got " + std::to_string(files.size()) + " (see shapetf pca train --help)"};
  }
  DescriptionSet set;
  loadDescriptions(files, set);
  SoPCA* pca = new SoPCA;
  pca->ref();
  std::string failure;
  {
    QuietCoin quiet;
    pca->informationPercentage.setValue(static_cast<float>(keep));
    for (size_t i = 0; i < set.tfs.size() && failure.empty(); ++i) {
      pca->params.setValue(set.tfs[i]);
      const int before = pca->numTFs.getValue();
      pca->save.touch();
      if (pca->numTFs.getValue() != before + 1) {
        failure = files[i] + ": " + pca->status.getValue().getString();
        break;
      }
      // Name the stored TF after its file; a clash (same stem twice) keeps the default name.
      pca->selected.setValue(before);
      pca->newName.setValue(fileStem(files[i]).c_str());
      pca->rename.touch();
    }
    pca->selected.setValue(0);
    pca->newName.setValue("");
    if (failure.empty() && perTissue) {
      pca->perTissue.setValue(TRUE);
      if (pca->tissues.getNum() == 0) failure = "--per-tissue: " + std::string(pca->tissueStatus.getValue().getString());
    }
    if (failure.empty()) {
      pca->params.setValue(set.tfs.front());
      pca->perform.touch();
    }
  }
  std::string error;
  if (failure.empty() && !ShapeTF::writeIvFile(output, pca, &error)) failure = error;
  if (!failure.empty()) {
    pca->unref();
    throw UsageError{failure};
  }
  const shapetf::PcaModel& m = pca->getModel();
  std::vector<double> cumulated;
  double sum = 0.0;
  for (double p : m.percentages) cumulated.push_back(sum += p);
  if (json) {
    std::printf("{\n  \"files\": [");
    for (size_t i = 0; i < files.size(); ++i) std::printf("%s%s", i ? ", " : "", jsonString(files[i]).c_str());
    std::printf("],\n%s  \"model\": %s,\n  \"numTFs\": %d,\n  \"numParamsPerTF\": %d,\n  \"informationPercentage\": %.9g,\n",
                set.twoD ? "  \"dimension\": 2,\n" : "", jsonString(output).c_str(), m.numTFs, m.numParams, keep);
    printList("eigenvalues", m.eigenvalues);
    printList("percentages", m.percentages);
    printList("cumulatedPercentages", cumulated);
    std::printf("  \"numEigenvectors\": %d\n}\n", m.numEigenvectors);
  } else {
    if (set.twoD) {
      std::printf("trained on %d 2D TFs of %d parameters (%d primitives x 9)\n", m.numTFs, m.numParams, m.numParams / 9);
    } else {
      std::printf("trained on %d TFs of %d parameters\n", m.numTFs, m.numParams);
    }
    std::printf("%-10s %14s %10s %10s\n", "component", "eigenvalue", "percent", "cumulated");
    for (size_t c = 0; c < m.eigenvalues.size(); ++c) {
      std::printf("%-10zu %14.6e %10.4f %10.4f%s\n", c + 1, m.eigenvalues[c], m.percentages[c], cumulated[c],
                  static_cast<int>(c) < m.numEigenvectors ? "  kept" : "");
    }
    std::printf("%s\n", m.status.c_str());
    if (perTissue) std::printf("per-tissue models: %s\n", pca->tissueStatus.getValue().getString());
    std::printf("wrote %s\n", output.c_str());
  }
  pca->unref();
  return kExitOk;
}

int runApply(const std::vector<std::string>& args) {
  if (wantsHelp(args)) return std::fputs(kApplyHelp, stdout), kExitOk;
  std::string model;
  std::string output;
  std::vector<float> sliders;
  std::vector<std::pair<std::string, float>> tissueSliders;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--tissue") {
      const std::string& v = optionValue(args, i);
      const size_t eq = v.find('=');
      if (eq == std::string::npos || eq == 0) throw UsageError{"--tissue \"" + v + "\" is not NAME=S"};
      const double s = parseNumber("--tissue " + v.substr(0, eq), v.substr(eq + 1));
      if (!(s >= 0.0 && s <= 1.0)) throw UsageError{"--tissue " + v + ": the slider is outside [0, 1]"};
      tissueSliders.emplace_back(v.substr(0, eq), static_cast<float>(s));
    } else if (a == "--slider") {
      const double s = parseNumber("--slider", optionValue(args, i));
      if (!(s >= 0.0 && s <= 1.0)) throw UsageError{"--slider " + args[i] + " is outside [0, 1]"};
      sliders.push_back(static_cast<float>(s));
    } else if (a == "-o") {
      output = optionValue(args, i);
    } else if (!a.empty() && a[0] == '-') {
      throw UsageError{"unknown option \"" + a + "\" (see shapetf pca apply --help)"};
    } else if (model.empty()) {
      model = a;
    } else {
      throw UsageError{"one model file only, got \"" + model + "\" and \"" + a + "\""};
    }
  }
  if (model.empty()) throw UsageError{"no model file given (see shapetf pca apply --help)"};
  if (output.empty()) throw UsageError{"no output file given (-o TF.iv)"};
  if (sliders.empty() && tissueSliders.empty()) throw UsageError{"no --slider or --tissue given"};
  std::string error;
  std::vector<std::string> warnings;
  SoSeparator* root = ShapeTF::readIvFile(model, &error, &warnings);
  if (!root) throw UsageError{error};
  root->ref();
  auto fail = [&](const std::string& message) {
    root->unref();
    throw UsageError{model + ": " + message};
  };
  auto* pca = static_cast<SoPCA*>(ShapeTF::findFirstNode(root, SoPCA::getClassTypeId()));
  if (!pca) fail("holds no SoPCA node");
  if (pca->numEigenvectors.getValue() <= 0) fail("holds no usable model (" + std::string(pca->status.getValue().getString()) + ")");
  SoNode* params = pca->params.getValue();
  if (!params || (!params->isOfType(SoTFParams1D::getClassTypeId()) && !params->isOfType(SoTFParams2D::getClassTypeId())))
    fail("the SoPCA has no SoTFParams1D (nor SoTFParams2D) in params to write the output into");
  if (!sliders.empty() && static_cast<int>(sliders.size()) != pca->numEigenvectors.getValue()) {
    fail("the model keeps " + std::to_string(pca->numEigenvectors.getValue()) + " components, got " +
         std::to_string(sliders.size()) + " --slider values");
  }
  std::string status = "output of the model file";
  if (!sliders.empty()) {
    QuietCoin quiet;
    pca->sliders.setValues(0, static_cast<int>(sliders.size()), sliders.data());
    pca->perform.touch();
    status = pca->status.getValue().getString();
    if (status.rfind("output written", 0) != 0) fail(status);
  }
  for (const auto& [name, value] : tissueSliders) {
    int index = -1;
    for (int t = 0; t < pca->tissues.getNum(); ++t)
      if (name == pca->tissues[t].getString()) index = t;
    if (index < 0) {
      std::string known;
      for (int t = 0; t < pca->tissues.getNum(); ++t) known += (t ? ", " : "") + std::string(pca->tissues[t].getString());
      fail("--tissue " + name + ": the model has no slider for that tissue (tissues with a slider: " +
           (known.empty() ? "none; " + std::string(pca->tissueStatus.getValue().getString()) : known) + ")");
    }
    QuietCoin quiet;
    pca->tissueSliders.set1Value(index, value);
    const std::string tissueStatus = pca->tissueStatus.getValue().getString();
    if (tissueStatus.rfind("moved", 0) != 0 && tissueStatus != "tissue sliders unchanged") fail(tissueStatus);
    status += "; " + tissueStatus;
  }
  params->ref();
  root->unref();
  const bool ok = ShapeTF::writeIvFile(output, params, &error);
  params->unref();
  if (!ok) throw UsageError{error};
  std::printf("%s: %s\n", output.c_str(), status.c_str());
  return kExitOk;
}

} // namespace

int runPca(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kPcaHelp, args.empty() ? stderr : stdout);
    if (args.empty()) throw UsageError{"needs a subcommand: train, apply or loo"};
    return kExitOk;
  }
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  if (args[0] == "train") return runTrain(rest);
  if (args[0] == "apply") return runApply(rest);
  if (args[0] == "loo") return runLoo(rest);
  if (args[0] == "expert-2d") return runExpert2D(rest);
  throw UsageError{"unknown subcommand \"" + args[0] + "\" (train, apply, loo or expert-2d)"};
}

} // namespace shapetf::cli
