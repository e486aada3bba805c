#include "Command.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/TissuePca.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace shapetf::cli {
namespace {

const char* kPcaHelp =
    "usage: shapetf pca train TF.iv... [--keep F] [--per-tissue] -o MODEL.iv [--json]\n"
    "       shapetf pca apply MODEL.iv [--slider S ...] [--tissue NAME=S ...] -o TF.iv\n"
    "       shapetf pca loo TF.iv... [--per-tissue]\n"
    "\n"
    "The statistical TF model (SoPCA): `train` learns it from expert TFs, `apply` turns slider\n"
    "positions into a TF, `loo` validates it leave-one-out. `shapetf pca SUBCOMMAND --help` for each.\n";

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
    "The model is fitted and printed the same way, but SoPCA holds 1D descriptions only so far, so\n"
    "-o gets the mean 2D TF (an SoTFParams2D: the first file's description with the mean parameter\n"
    "vector, repaired on each axis), not an SoPCA; --per-tissue is 1D only.\n";

const char* kApplyHelp =
    "usage: shapetf pca apply MODEL.iv [--slider S ...] [--tissue NAME=S ...] -o TF.iv\n"
    "\n"
    "Reads the SoPCA in MODEL.iv, sets its sliders (one --slider per kept component, each in [0, 1],\n"
    "in order) and writes the output TF t = M + P v (heights limited to the stored range, trapezoids\n"
    "repaired to valid ones; each such change is printed) to TF.iv as an SoTFParams1D.\n"
    "  --tissue NAME=S  then move tissue NAME's own slider (a model trained with --per-tissue) to S\n"
    "                   in [0, 1]; only that tissue's trapezoids change. Without --slider the\n"
    "                   model file's output TF is the start.\n";

const char* kLooHelp =
    "usage: shapetf pca loo TF.iv... [--per-tissue]\n"
    "\n"
    "Leave-one-out validation (at least three files): for each TF, a model is trained on the others\n"
    "and the TF is reconstructed from its projection onto k = 0 (the mean) .. K components. Prints,\n"
    "per held-out TF and k, the largest edge-point error in data units (the first file's dataRange,\n"
    "HU for CT) and the largest height error (opacity), then a summary per k (mean and max).\n"
    "  --per-tissue  validate per-tissue models instead (each tissue reconstructed from min(k, its\n"
    "                rank) components of its own model) and print the global summary beside it;\n"
    "                every trapezoid must be named, the same in every file\n";

// Swallows SoDebugError messages (the node's refusals) while alive; the command reports them itself.
class QuietCoin {
public:
  QuietCoin() : cb_(SoDebugError::getHandlerCallback()), data_(SoDebugError::getHandlerData()) {
    SoDebugError::setHandlerCallback([](const SoError*, void*) {}, nullptr);
  }
  ~QuietCoin() { SoDebugError::setHandlerCallback(cb_, data_); }
  QuietCoin(const QuietCoin&) = delete;
  QuietCoin& operator=(const QuietCoin&) = delete;

private:
  SoErrorCB* cb_;
  void* data_;
};

double parseNumber(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    throw UsageError{option + " \"" + text + "\" is not a number"};
  }
  return v;
}

const std::string& optionValue(const std::vector<std::string>& args, size_t& i) {
  if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
  return args[++i];
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::vector<bool> rampsOf(SoTFParams1D* p) {
  std::vector<bool> ramps;
  for (int i = 0; i < p->getNumTrapezoids(); ++i) ramps.push_back(p->getTrapezoid(i)->isSimple.getValue() != FALSE);
  return ramps;
}

// Loads every file, checking that each holds a description with the first file's parameter count.
std::vector<SoTFParams1D*> loadAll(const std::vector<std::string>& files) {
  std::vector<SoTFParams1D*> out;
  try {
    for (const auto& f : files) {
      if (holds2DTransferFunction(f)) {
        if (&f == &files.front()) {
          throw UsageError{f + ": is a 2D TF (SoTFParams2D); only `pca train` reads 2D TFs so far"};
        }
        throw UsageError{f + ": is a 2D TF (SoTFParams2D, 9 parameters per primitive), " + files.front() +
                         " a 1D one (SoTFParams1D, 5 per trapezoid): all inputs must have the same dimension"};
      }
      out.push_back(loadTransferFunction(f));
      const size_t count = out.back()->getParameterVector().size();
      const size_t first = out.front()->getParameterVector().size();
      if (count != first) {
        throw UsageError{f + ": has " + std::to_string(count) + " parameters (" + std::to_string(count / 5) +
                         " trapezoids), " + files.front() + " has " + std::to_string(first)};
      }
    }
  } catch (...) {
    for (auto* p : out) p->unref();
    throw;
  }
  return out;
}

void printList(const char* name, const std::vector<double>& values, bool last = false) {
  std::printf("  \"%s\": [", name);
  for (size_t i = 0; i < values.size(); ++i) std::printf("%s%.9g", i ? ", " : "", values[i]);
  std::printf("]%s\n", last ? "" : ",");
}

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
  if (holds2DTransferFunction(files.front())) return runPcaTrain2D(files, output, keep, json, perTissue);
  std::vector<SoTFParams1D*> tfs = loadAll(files);
  SoPCA* pca = new SoPCA;
  pca->ref();
  auto release = [&] {
    pca->unref();
    for (auto* p : tfs) p->unref();
  };
  std::string failure;
  {
    QuietCoin quiet;
    pca->informationPercentage.setValue(static_cast<float>(keep));
    for (size_t i = 0; i < tfs.size() && failure.empty(); ++i) {
      pca->params.setValue(tfs[i]);
      const int before = pca->numTFs.getValue();
      pca->save.touch();
      if (pca->numTFs.getValue() != before + 1) {
        failure = files[i] + ": " + pca->status.getValue().getString();
        break;
      }
      // Name the stored TF after its file; a clash (same stem twice) keeps the default name.
      const size_t slash = files[i].find_last_of('/');
      std::string stem = files[i].substr(slash == std::string::npos ? 0 : slash + 1);
      if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, ".iv") == 0) stem.resize(stem.size() - 3);
      pca->selected.setValue(before);
      pca->newName.setValue(stem.c_str());
      pca->rename.touch();
    }
    pca->selected.setValue(0);
    pca->newName.setValue("");
    if (failure.empty() && perTissue) {
      pca->perTissue.setValue(TRUE);
      if (pca->tissues.getNum() == 0) failure = "--per-tissue: " + std::string(pca->tissueStatus.getValue().getString());
    }
    if (failure.empty()) {
      pca->params.setValue(tfs.front());
      pca->perform.touch();
    }
  }
  std::string error;
  if (failure.empty() && !ShapeTF::writeIvFile(output, pca, &error)) failure = error;
  if (!failure.empty()) {
    release();
    throw UsageError{failure};
  }
  const shapetf::PcaModel& m = pca->getModel();
  std::vector<double> cumulated;
  double sum = 0.0;
  for (double p : m.percentages) cumulated.push_back(sum += p);
  if (json) {
    std::printf("{\n  \"files\": [");
    for (size_t i = 0; i < files.size(); ++i) std::printf("%s%s", i ? ", " : "", jsonString(files[i]).c_str());
    std::printf("],\n  \"model\": %s,\n  \"numTFs\": %d,\n  \"numParamsPerTF\": %d,\n  \"informationPercentage\": %.9g,\n",
                jsonString(output).c_str(), m.numTFs, m.numParams, keep);
    printList("eigenvalues", m.eigenvalues);
    printList("percentages", m.percentages);
    printList("cumulatedPercentages", cumulated);
    std::printf("  \"numEigenvectors\": %d\n}\n", m.numEigenvectors);
  } else {
    std::printf("trained on %d TFs of %d parameters\n%-10s %14s %10s %10s\n", m.numTFs, m.numParams, "component",
                "eigenvalue", "percent", "cumulated");
    for (size_t c = 0; c < m.eigenvalues.size(); ++c) {
      std::printf("%-10zu %14.6e %10.4f %10.4f%s\n", c + 1, m.eigenvalues[c], m.percentages[c], cumulated[c],
                  static_cast<int>(c) < m.numEigenvectors ? "  kept" : "");
    }
    std::printf("%s\n", m.status.c_str());
    if (perTissue) std::printf("per-tissue models: %s\n", pca->tissueStatus.getValue().getString());
    std::printf("wrote %s\n", output.c_str());
  }
  release();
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
  auto* params = dynamic_cast<SoTFParams1D*>(pca->params.getValue());
  if (!params) fail("the SoPCA has no SoTFParams1D in params to write the output into");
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

// Leave-one-out of the per-tissue models beside the global one (docs/pca.md).
int runLooPerTissue(const std::vector<std::string>& files) {
  std::vector<SoTFParams1D*> tfs = loadAll(files);
  std::vector<std::vector<float>> vectors;
  std::vector<std::vector<std::string>> names;
  for (auto* p : tfs) {
    vectors.push_back(p->getParameterVector());
    names.push_back(shapetf::trapezoidTissues(p->toModel()));
  }
  const std::vector<bool> ramps = rampsOf(tfs.front());
  const shapetf::TransferFunction first = tfs.front()->toModel();
  for (auto* p : tfs) p->unref();
  for (size_t f = 1; f < files.size(); ++f) {
    for (size_t i = 0; i < names[f].size(); ++i) {
      if (names[f][i] != names[0][i]) {
        throw UsageError{"--per-tissue: " + files[f] + " names trapezoid " + std::to_string(i) + " \"" + names[f][i] +
                         "\", " + files[0] + " \"" + names[0][i] + "\" (the files must name their trapezoids alike)"};
      }
    }
  }
  shapetf::LooReport global, tissue;
  try {
    global = shapetf::leaveOneOut(vectors, ramps, first.dataMin, first.dataMax);
    tissue = shapetf::leaveOneOutPerTissue(vectors, ramps, names[0], first.dataMin, first.dataMax);
  } catch (const shapetf::Error& e) {
    throw UsageError{std::string("--per-tissue: ") + e.what()};
  }
  std::string tissueList;
  for (const auto& n : names[0]) tissueList += (tissueList.empty() ? "" : ", ") + n;
  std::printf("per-tissue leave-one-out on %zu TFs of %zu parameters (trapezoids: %s); edge errors in data units "
              "of [%g, %g], height errors in opacity\n%-24s %3s %12s %12s\n", files.size(), vectors.front().size(),
              tissueList.c_str(), first.dataMin, first.dataMax, "held-out TF", "k", "edge error", "height error");
  for (const auto& fold : tissue.folds)
    for (const auto& e : fold.errors)
      std::printf("%-24s %3d %12.4f %12.4f\n", files[fold.heldOut].c_str(), e.components, e.edgeError, e.heightError);
  std::printf("\nsummary over held-out TFs: global model | per-tissue models (k components each, at most the "
              "tissue's rank)\n%3s %6s %10s %10s %10s %10s | %6s %10s %10s %10s %10s\n", "k", "folds", "mean edge",
              "max edge", "mean h", "max h", "folds", "mean edge", "max edge", "mean h", "max h");
  const size_t rows = std::max(global.summary.size(), tissue.summary.size());
  for (size_t k = 0; k < rows; ++k) {
    std::printf("%3zu", k);
    for (const auto* report : {&global, &tissue}) {
      if (k < report->summary.size()) {
        const auto& r = report->summary[k];
        std::printf(" %s%6d %10.4f %10.4f %10.4f %10.4f", report == &tissue ? "| " : "", r.folds, r.meanEdgeError,
                    r.maxEdgeError, r.meanHeightError, r.maxHeightError);
      } else {
        std::printf(" %s%6s %10s %10s %10s %10s", report == &tissue ? "| " : "", "-", "-", "-", "-", "-");
      }
    }
    std::printf("\n");
  }
  return kExitOk;
}

int runLoo(const std::vector<std::string>& args) {
  if (wantsHelp(args)) return std::fputs(kLooHelp, stdout), kExitOk;
  bool perTissue = false;
  std::vector<std::string> files;
  for (const auto& a : args) {
    if (a == "--per-tissue") perTissue = true;
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option \"" + a + "\" (see shapetf pca loo --help)"};
    else files.push_back(a);
  }
  if (files.size() < 3) throw UsageError{"needs at least three TF files, got " + std::to_string(files.size())};
  if (perTissue) return runLooPerTissue(files);
  const std::vector<std::string>& args_ = files;
  std::vector<SoTFParams1D*> tfs = loadAll(args_);
  std::vector<std::vector<float>> vectors;
  for (auto* p : tfs) vectors.push_back(p->getParameterVector());
  const std::vector<bool> ramps = rampsOf(tfs.front());
  const shapetf::TransferFunction first = tfs.front()->toModel();
  for (auto* p : tfs) p->unref();
  shapetf::LooReport report;
  try {
    report = shapetf::leaveOneOut(vectors, ramps, first.dataMin, first.dataMax);
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  std::printf("leave-one-out on %zu TFs of %zu parameters; edge errors in data units of [%g, %g], height errors "
              "in opacity\n%-24s %3s %12s %12s\n", args_.size(), vectors.front().size(), first.dataMin, first.dataMax,
              "held-out TF", "k", "edge error", "height error");
  for (const auto& fold : report.folds) {
    for (const auto& e : fold.errors) {
      std::printf("%-24s %3d %12.4f %12.4f\n", args_[fold.heldOut].c_str(), e.components, e.edgeError, e.heightError);
    }
  }
  std::printf("\nsummary over held-out TFs (k = 0 is the mean alone)\n%3s %6s %12s %12s %12s %12s\n", "k", "folds",
              "mean edge", "max edge", "mean height", "max height");
  for (const auto& r : report.summary) {
    std::printf("%3d %6d %12.4f %12.4f %12.4f %12.4f\n", r.components, r.folds, r.meanEdgeError, r.maxEdgeError,
                r.meanHeightError, r.maxHeightError);
  }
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
  throw UsageError{"unknown subcommand \"" + args[0] + "\" (train, apply or loo)"};
}

} // namespace shapetf::cli
