// `shapetf pca loo`: leave-one-out validation of the PCA model (core/LeaveOneOut.h) on 1D or 2D
// TF files, globally or per tissue (docs/pca.md).
#include "PcaShared.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/LeaveOneOut.h>
#include <ShapeTF/core/TissuePca.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace shapetf::cli::pca {
namespace {

const char* kLooHelp =
    "usage: shapetf pca loo TF.iv... [--per-tissue]\n"
    "\n"
    "Leave-one-out validation (at least three files): for each TF, a model is trained on the others\n"
    "and the TF is reconstructed from its projection onto k = 0 (the mean) .. K components. Prints,\n"
    "per held-out TF and k, the largest edge-point error in data units (the first file's dataRange,\n"
    "HU for CT) and the largest height error (opacity), then a summary per k (mean and max).\n"
    "  --per-tissue  validate per-tissue models instead (each tissue reconstructed from min(k, its\n"
    "                rank) components of its own model) and print the global summary beside it;\n"
    "                every trapezoid must be named, the same in every file\n"
    "2D files (SoTFParams2D, nine parameters per primitive) are read too, all of one dimension; their\n"
    "report adds the largest gradient-position error in units of the first file's gradientRange\n"
    "(HU/mm).\n";

struct Ranges {
  double dataMin = 0.0, dataMax = 1.0, gradientMin = 0.0, gradientMax = 1.0;
};

Ranges rangesOf(const DescriptionSet& set) {
  Ranges r;
  r.dataMin = set.dataMin(0);
  r.dataMax = set.dataMax(0);
  if (set.twoD) {
    r.gradientMin = set.gradientMin(0);
    r.gradientMax = set.gradientMax(0);
  }
  return r;
}

// The 2D report: the 1D columns plus the gradient-position error in HU/mm.
int print2D(const std::vector<std::string>& files, size_t params, const Ranges& first, const shapetf::LooReport& report) {
  std::printf("leave-one-out on %zu 2D TFs of %zu parameters (%zu primitives x 9); edge errors in data units of "
              "[%g, %g], gradient errors in units of [%g, %g], height errors in opacity\n%-24s %3s %12s %12s %14s\n",
              files.size(), params, params / 9, first.dataMin, first.dataMax, first.gradientMin, first.gradientMax,
              "held-out TF", "k", "edge error", "height error", "gradient error");
  for (const auto& fold : report.folds)
    for (const auto& e : fold.errors)
      std::printf("%-24s %3d %12.4f %12.4f %14.4f\n", files[fold.heldOut].c_str(), e.components, e.edgeError,
                  e.heightError, e.gradientError);
  std::printf("\nsummary over held-out TFs (k = 0 is the mean alone)\n%3s %6s %12s %12s %12s %12s %14s %14s\n", "k",
              "folds", "mean edge", "max edge", "mean height", "max height", "mean gradient", "max gradient");
  for (const auto& r : report.summary)
    std::printf("%3d %6d %12.4f %12.4f %12.4f %12.4f %14.4f %14.4f\n", r.components, r.folds, r.meanEdgeError,
                r.maxEdgeError, r.meanHeightError, r.maxHeightError, r.meanGradientError, r.maxGradientError);
  return kExitOk;
}

// Leave-one-out of the per-tissue models beside the global one (docs/pca.md).
int runLooPerTissue(const std::vector<std::string>& files) {
  DescriptionSet set;
  loadDescriptions(files, set);
  std::vector<std::vector<float>> vectors;
  std::vector<std::vector<std::string>> names;
  for (size_t i = 0; i < set.tfs.size(); ++i) {
    vectors.push_back(set.parameters(i));
    names.push_back(set.tissues(i));
  }
  const std::vector<bool> ramps = set.ramps(0);
  const Ranges first = rangesOf(set);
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
    if (set.twoD) {
      global = shapetf::leaveOneOut2D(vectors, ramps, first.dataMin, first.dataMax, first.gradientMin, first.gradientMax);
      tissue = shapetf::leaveOneOutPerTissue2D(vectors, ramps, names[0], first.dataMin, first.dataMax, first.gradientMin,
                                               first.gradientMax);
    } else {
      global = shapetf::leaveOneOut(vectors, ramps, first.dataMin, first.dataMax);
      tissue = shapetf::leaveOneOutPerTissue(vectors, ramps, names[0], first.dataMin, first.dataMax);
    }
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

} // namespace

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
  DescriptionSet set;
  loadDescriptions(args_, set);
  std::vector<std::vector<float>> vectors;
  for (size_t i = 0; i < set.tfs.size(); ++i) vectors.push_back(set.parameters(i));
  const std::vector<bool> ramps = set.ramps(0);
  const Ranges first = rangesOf(set);
  shapetf::LooReport report;
  try {
    report = set.twoD ? shapetf::leaveOneOut2D(vectors, ramps, first.dataMin, first.dataMax, first.gradientMin,
                                               first.gradientMax)
                      : shapetf::leaveOneOut(vectors, ramps, first.dataMin, first.dataMax);
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  if (set.twoD) return print2D(args_, vectors.front().size(), first, report);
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


} // namespace shapetf::cli::pca
