#include <ShapeTF/core/TransferFunction2D.h>

#include <ShapeTF/core/Error.h>

#include <cmath>
#include <sstream>

namespace shapetf {
namespace {

std::string format(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

} // namespace

std::string checkGradientRange(float min, float max) {
  const std::string range = "gradient range " + format(min) + " .. " + format(max) + " HU/mm";
  if (!std::isfinite(min) || !std::isfinite(max)) return range + " is not finite";
  if (min == max) return range + " is empty (min = max)";
  if (min > max) return range + " is reversed (min > max)";
  if (min < 0.0f) return range + " starts below 0 (gradient magnitudes are never negative)";
  return {};
}

TransferFunction2D toTransferFunction2D(const TransferFunction& tf, float gradientMin, float gradientMax) {
  const std::string problem = checkGradientRange(gradientMin, gradientMax);
  if (!problem.empty()) throw Error(problem);
  TransferFunction2D out;
  for (const Trapezoid& t : tf.trapezoids) out.primitives.push_back(fullGradientRange(t));
  out.globalColors = tf.globalColors;
  out.dataMin = tf.dataMin;
  out.dataMax = tf.dataMax;
  out.bitsUsed = tf.bitsUsed;
  out.gradientMin = gradientMin;
  out.gradientMax = gradientMax;
  return out;
}

TransferFunction valueAxis(const TransferFunction2D& tf) {
  TransferFunction out;
  for (const Trapezoid2D& t : tf.primitives) out.trapezoids.push_back(t.value);
  out.globalColors = tf.globalColors;
  out.dataMin = tf.dataMin;
  out.dataMax = tf.dataMax;
  out.bitsUsed = tf.bitsUsed;
  return out;
}

std::vector<float> parameterVector(const TransferFunction2D& tf) {
  std::vector<float> out;
  out.reserve(tf.primitives.size() * Trapezoid2D::kParameterCount);
  for (const Trapezoid2D& p : tf.primitives) {
    const Trapezoid& t = p.value;
    out.insert(out.end(), {t.lowerLeft, t.lowerRight, t.upperLeft, t.upperRight, t.height, p.gradientLowerLeft,
                           p.gradientLowerRight, p.gradientUpperLeft, p.gradientUpperRight});
  }
  return out;
}

void setParameterVector(TransferFunction2D& tf, const std::vector<float>& params) {
  const size_t count = tf.primitives.size();
  const size_t expected = count * Trapezoid2D::kParameterCount;
  if (params.size() != expected) {
    std::string hint;
    if (params.size() == count * Trapezoid::kParameterCount && count > 0) {
      hint = " (that is the length of a 1D vector: 5 per trapezoid; a 2D vector has 9 per primitive)";
    }
    throw Error("parameter vector has " + std::to_string(params.size()) + " entries, the 2D transfer function with " +
                std::to_string(count) + " primitives needs " + std::to_string(expected) + hint);
  }
  for (size_t i = 0; i < params.size(); ++i) {
    if (!std::isfinite(params[i])) {
      throw Error("parameter vector entry " + std::to_string(i) + " (primitive " +
                  std::to_string(i / Trapezoid2D::kParameterCount) + ") is not a finite number");
    }
  }
  for (size_t k = 0; k < count; ++k) {
    const float* p = &params[k * Trapezoid2D::kParameterCount];
    Trapezoid2D& t = tf.primitives[k];
    t.value.lowerLeft = p[0];
    t.value.lowerRight = p[1];
    t.value.upperLeft = p[2];
    t.value.upperRight = p[3];
    t.value.height = p[4];
    t.gradientLowerLeft = p[5];
    t.gradientLowerRight = p[6];
    t.gradientUpperLeft = p[7];
    t.gradientUpperRight = p[8];
  }
}

std::vector<std::string> primitiveTissues(const TransferFunction2D& tf) {
  std::vector<std::string> out;
  for (const Trapezoid2D& t : tf.primitives) out.push_back(t.value.tissue);
  return out;
}

} // namespace shapetf
