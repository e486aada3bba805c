// `shapetf pca train` on 2D TF files (issue 16): the PCA model of core/PcaModel.h over the
// nine-per-primitive parameter vectors, and the mean 2D TF as the output file, since SoPCA takes
// 1D descriptions only so far (SoPCA on 2D TFs is a later step).
#include "Command.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaModel.h>
#include <ShapeTF/core/TransferFunction2D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <string>

namespace shapetf::cli {
namespace {

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

void printList(const char* name, const std::vector<double>& values) {
  std::printf("  \"%s\": [", name);
  for (size_t i = 0; i < values.size(); ++i) std::printf("%s%.9g", i ? ", " : "", values[i]);
  std::printf("],\n");
}

// Loads every file as a 2D TF (SoTFParams2D::readFile(): usable and valid on both axes), checking
// that each has the first file's number of primitives.
std::vector<SoTFParams2D*> loadAll2D(const std::vector<std::string>& files);

} // namespace

// A read error is left to the loaders to report.
bool holds2DTransferFunction(const std::string& path) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) return false;
  root->ref();
  const bool found = ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId()) != nullptr;
  root->unref();
  return found;
}

namespace {

std::vector<SoTFParams2D*> loadAll2D(const std::vector<std::string>& files) {
  std::vector<SoTFParams2D*> out;
  try {
    for (const auto& f : files) {
      std::string error;
      SoTFParams2D* p = SoTFParams2D::readFile(f, &error);
      if (!p) {
        if (error.find("holds an SoTFParams1D") != std::string::npos) {
          throw UsageError{f + ": is a 1D TF (SoTFParams1D, 5 parameters per trapezoid), " + files.front() +
                           " a 2D one (SoTFParams2D, 9 per primitive): all inputs must have the same dimension"};
        }
        throw UsageError{error};
      }
      out.push_back(p);
      const int count = p->getNumTrapezoids();
      const int first = out.front()->getNumTrapezoids();
      if (count != first) {
        throw UsageError{f + ": has " + std::to_string(count) + " 2D primitives (" +
                         std::to_string(count * shapetf::Trapezoid2D::kParameterCount) + " parameters), " +
                         files.front() + " has " + std::to_string(first) + " (" +
                         std::to_string(first * shapetf::Trapezoid2D::kParameterCount) + ")"};
      }
    }
  } catch (...) {
    for (auto* p : out) p->unref();
    throw;
  }
  return out;
}

} // namespace

// `pca train` on 2D files: the model of core/PcaModel.h over 9-per-primitive vectors, and the mean
// 2D TF as the output file (SoPCA takes 1D descriptions only so far).
int runPcaTrain2D(const std::vector<std::string>& files, const std::string& output, double keep, bool json,
               bool perTissue) {
  if (perTissue) throw UsageError{"--per-tissue: per-tissue models are for 1D TFs only so far, " + files.front() + " is 2D"};
  std::vector<SoTFParams2D*> tfs = loadAll2D(files);
  std::vector<std::vector<float>> vectors;
  for (auto* p : tfs) vectors.push_back(p->getParameterVector());
  shapetf::TransferFunction2D mean = tfs.front()->toModel();
  const int units = tfs.front()->units.getValue();
  const int gradientUnits = tfs.front()->gradientUnits.getValue();
  for (auto* p : tfs) p->unref();
  for (size_t i = 0; i < vectors.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (vectors[i] == vectors[j]) throw UsageError{files[i] + ": the same parameter vector as " + files[j]};
  const int n = static_cast<int>(vectors.size());
  const int p = static_cast<int>(vectors.front().size());
  std::vector<float> data;
  for (const auto& v : vectors) data.insert(data.end(), v.begin(), v.end());
  shapetf::PcaModel m;
  try {
    m = shapetf::fitPcaModel(data, n, p, keep);
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  std::vector<float> meanVector;
  for (double v : m.mean) meanVector.push_back(static_cast<float>(v));
  std::string repairs;
  try {
    shapetf::setParameterVector(mean, meanVector);
  } catch (const shapetf::Error& e) {
    throw UsageError{e.what()};
  }
  for (size_t k = 0; k < mean.primitives.size(); ++k) {
    const auto violations = shapetf::checkTrapezoid2D(mean.primitives[k]);
    if (violations.empty()) continue;
    repairs += "; primitive " + std::to_string(k) + " repaired (" + shapetf::describeViolations(violations) + ")";
    mean.primitives[k] = shapetf::repairTrapezoid2D(mean.primitives[k]);
  }
  SoTFParams2D* out = new SoTFParams2D;
  out->ref();
  out->setFromModel(mean);
  out->units.setValue(units);
  out->gradientUnits.setValue(gradientUnits);
  std::string error;
  const bool ok = ShapeTF::writeIvFile(output, out, &error);
  out->unref();
  if (!ok) throw UsageError{error};
  std::vector<double> cumulated;
  double sum = 0.0;
  for (double v : m.percentages) cumulated.push_back(sum += v);
  if (json) {
    std::printf("{\n  \"files\": [");
    for (size_t i = 0; i < files.size(); ++i) std::printf("%s%s", i ? ", " : "", jsonString(files[i]).c_str());
    std::printf("],\n  \"dimension\": 2,\n  \"meanTF\": %s,\n  \"numTFs\": %d,\n  \"numParamsPerTF\": %d,\n"
                "  \"informationPercentage\": %.9g,\n", jsonString(output).c_str(), m.numTFs, m.numParams, keep);
    printList("eigenvalues", m.eigenvalues);
    printList("percentages", m.percentages);
    printList("cumulatedPercentages", cumulated);
    std::printf("  \"numEigenvectors\": %d\n}\n", m.numEigenvectors);
  } else {
    std::printf("trained on %d 2D TFs of %d parameters (%d primitives x 9)\n%-10s %14s %10s %10s\n", m.numTFs,
                m.numParams, m.numParams / 9, "component", "eigenvalue", "percent", "cumulated");
    for (size_t c = 0; c < m.eigenvalues.size(); ++c) {
      std::printf("%-10zu %14.6e %10.4f %10.4f%s\n", c + 1, m.eigenvalues[c], m.percentages[c], cumulated[c],
                  static_cast<int>(c) < m.numEigenvectors ? "  kept" : "");
    }
    std::printf("%s\n", m.status.c_str());
    std::printf("wrote %s: the mean 2D TF%s (SoPCA takes 1D descriptions only so far)\n", output.c_str(),
                repairs.c_str());
  }
  return kExitOk;
}

} // namespace shapetf::cli
