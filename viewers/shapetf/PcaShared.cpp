#include "PcaShared.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTrapezoid.h>
#include <ShapeTF/nodes/SoTrapezoid2D.h>

#include <Inventor/nodes/SoSeparator.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace shapetf::cli {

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

namespace pca {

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

void printList(const char* name, const std::vector<double>& values, bool last) {
  std::printf("  \"%s\": [", name);
  for (size_t i = 0; i < values.size(); ++i) std::printf("%s%.9g", i ? ", " : "", values[i]);
  std::printf("]%s\n", last ? "" : ",");
}

std::string fileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string stem = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (stem.size() > 3 && stem.compare(stem.size() - 3, 3, ".iv") == 0) stem.resize(stem.size() - 3);
  return stem;
}

DescriptionSet::~DescriptionSet() {
  for (SoNode* n : tfs) n->unref();
}

std::vector<float> DescriptionSet::parameters(size_t i) const {
  if (twoD) return static_cast<SoTFParams2D*>(tfs[i])->getParameterVector();
  return static_cast<SoTFParams1D*>(tfs[i])->getParameterVector();
}

std::vector<bool> DescriptionSet::ramps(size_t i) const {
  std::vector<bool> out;
  if (twoD) {
    auto* p = static_cast<SoTFParams2D*>(tfs[i]);
    for (int k = 0; k < p->getNumTrapezoids(); ++k) {
      out.push_back(p->getTrapezoid(k)->isSimple.getValue() != FALSE);
      out.push_back(p->getTrapezoid(k)->gradientIsSimple.getValue() != FALSE);
    }
    return out;
  }
  auto* p = static_cast<SoTFParams1D*>(tfs[i]);
  for (int k = 0; k < p->getNumTrapezoids(); ++k) out.push_back(p->getTrapezoid(k)->isSimple.getValue() != FALSE);
  return out;
}

std::vector<std::string> DescriptionSet::tissues(size_t i) const {
  if (twoD) return shapetf::primitiveTissues(static_cast<SoTFParams2D*>(tfs[i])->toModel());
  return shapetf::trapezoidTissues(static_cast<SoTFParams1D*>(tfs[i])->toModel());
}

double DescriptionSet::dataMin(size_t i) const {
  return twoD ? static_cast<SoTFParams2D*>(tfs[i])->toModel().dataMin : static_cast<SoTFParams1D*>(tfs[i])->toModel().dataMin;
}

double DescriptionSet::dataMax(size_t i) const {
  return twoD ? static_cast<SoTFParams2D*>(tfs[i])->toModel().dataMax : static_cast<SoTFParams1D*>(tfs[i])->toModel().dataMax;
}

double DescriptionSet::gradientMin(size_t i) const { return static_cast<SoTFParams2D*>(tfs[i])->toModel().gradientMin; }
double DescriptionSet::gradientMax(size_t i) const { return static_cast<SoTFParams2D*>(tfs[i])->toModel().gradientMax; }

void loadDescriptions(const std::vector<std::string>& files, DescriptionSet& set) {
  set.twoD = !files.empty() && holds2DTransferFunction(files.front());
  for (const auto& f : files) {
    if (!set.twoD) {
      if (holds2DTransferFunction(f)) {
        throw UsageError{f + ": is a 2D TF (SoTFParams2D, 9 parameters per primitive), " + files.front() +
                         " a 1D one (SoTFParams1D, 5 per trapezoid): all inputs must have the same dimension"};
      }
      set.tfs.push_back(loadTransferFunction(f));
      const size_t count = set.parameters(set.tfs.size() - 1).size();
      const size_t first = set.parameters(0).size();
      if (count != first) {
        throw UsageError{f + ": has " + std::to_string(count) + " parameters (" + std::to_string(count / 5) +
                         " trapezoids), " + files.front() + " has " + std::to_string(first)};
      }
      continue;
    }
    std::string error;
    SoTFParams2D* p = SoTFParams2D::readFile(f, &error);
    if (!p) {
      if (error.find("holds an SoTFParams1D") != std::string::npos) {
        throw UsageError{f + ": is a 1D TF (SoTFParams1D, 5 parameters per trapezoid), " + files.front() +
                         " a 2D one (SoTFParams2D, 9 per primitive): all inputs must have the same dimension"};
      }
      throw UsageError{error};
    }
    set.tfs.push_back(p);
    const int count = p->getNumTrapezoids();
    const int first = static_cast<SoTFParams2D*>(set.tfs.front())->getNumTrapezoids();
    if (count != first) {
      throw UsageError{f + ": has " + std::to_string(count) + " 2D primitives (" + std::to_string(count * 9) +
                       " parameters), " + files.front() + " has " + std::to_string(first) + " (" +
                       std::to_string(first * 9) + ")"};
    }
  }
}

} // namespace pca
} // namespace shapetf::cli
