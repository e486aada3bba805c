#include <ShapeTF/core/TransferFunction.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shapetf {

std::vector<float> parameterVector(const TransferFunction& tf) {
  std::vector<float> out;
  out.reserve(tf.trapezoids.size() * Trapezoid::kParameterCount);
  for (const auto& t : tf.trapezoids) {
    out.insert(out.end(), {t.lowerLeft, t.lowerRight, t.upperLeft, t.upperRight, t.height});
  }
  return out;
}

void setParameterVector(TransferFunction& tf, const std::vector<float>& params) {
  const size_t expected = tf.trapezoids.size() * Trapezoid::kParameterCount;
  if (params.size() != expected) {
    throw Error("parameter vector has " + std::to_string(params.size()) + " entries, the transfer function with " +
                std::to_string(tf.trapezoids.size()) + " trapezoids needs " + std::to_string(expected));
  }
  for (size_t i = 0; i < params.size(); ++i) {
    if (!std::isfinite(params[i])) {
      throw Error("parameter vector entry " + std::to_string(i) + " is not a finite number");
    }
  }
  for (size_t k = 0; k < tf.trapezoids.size(); ++k) {
    const float* p = &params[k * Trapezoid::kParameterCount];
    Trapezoid& t = tf.trapezoids[k];
    t.lowerLeft = p[0];
    t.lowerRight = p[1];
    t.upperLeft = p[2];
    t.upperRight = p[3];
    t.height = p[4];
  }
}

std::vector<std::string> tissueNames(const TransferFunction& tf) {
  std::vector<std::string> out;
  for (const auto& t : tf.trapezoids)
    if (!t.tissue.empty() && std::find(out.begin(), out.end(), t.tissue) == out.end()) out.push_back(t.tissue);
  return out;
}

std::vector<std::string> trapezoidTissues(const TransferFunction& tf) {
  std::vector<std::string> out;
  for (const auto& t : tf.trapezoids) out.push_back(t.tissue);
  return out;
}

std::vector<int> trapezoidsOfTissue(const TransferFunction& tf, const std::string& tissue) {
  std::vector<int> out;
  if (tissue.empty()) return out;
  for (size_t i = 0; i < tf.trapezoids.size(); ++i)
    if (tf.trapezoids[i].tissue == tissue) out.push_back(static_cast<int>(i));
  return out;
}

} // namespace shapetf
