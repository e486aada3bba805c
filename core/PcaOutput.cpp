#include <ShapeTF/core/PcaOutput.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/Trapezoid.h>
#include <ShapeTF/core/Trapezoid2D.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shapetf {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void checkRamps(const PcaModel& m, const std::vector<bool>& ramps) {
  if (m.stride == Trapezoid2D::kParameterCount) {
    if (ramps.size() * Trapezoid2D::kParameterCount != static_cast<size_t>(m.numParams) * 2) {
      throw Error("PCA output: " + std::to_string(ramps.size()) +
                  " ramp flags (isSimple and gradientIsSimple of each primitive) for a 2D model of " +
                  std::to_string(m.numParams) + " parameters (" + std::to_string(m.numParams / 9 * 2) + " flags needed)");
    }
    return;
  }
  if (ramps.size() * Trapezoid::kParameterCount != static_cast<size_t>(m.numParams)) {
    throw Error("PCA output: the description has " + std::to_string(ramps.size()) + " trapezoids (" +
                std::to_string(ramps.size() * Trapezoid::kParameterCount) + " parameters), the model " +
                std::to_string(m.numParams) + " parameters");
  }
}

// One 2D primitive of t (9 entries at q) limited and repaired into o.
void rebuildPrimitive2D(const PcaModel& m, size_t k, const double* q, bool ramp, bool gradientRamp, float* o,
                        std::vector<std::string>* adjustments) {
  Trapezoid2D z;
  z.value.isSimple = ramp;
  z.value.lowerLeft = static_cast<float>(q[0]);
  z.value.lowerRight = static_cast<float>(q[1]);
  z.value.upperLeft = static_cast<float>(q[2]);
  z.value.upperRight = static_cast<float>(q[3]);
  const double limited = std::clamp(q[4], m.minHeight, m.maxHeight);
  if (limited != q[4] && adjustments) {
    adjustments->push_back("primitive " + std::to_string(k) + ": height " + number(q[4]) + " limited to " +
                           number(limited) + " (stored heights span [" + number(m.minHeight) + ", " +
                           number(m.maxHeight) + "])");
  }
  z.value.height = static_cast<float>(limited);
  z.gradientLowerLeft = static_cast<float>(q[5]);
  z.gradientLowerRight = static_cast<float>(q[6]);
  z.gradientUpperLeft = static_cast<float>(q[7]);
  z.gradientUpperRight = static_cast<float>(q[8]);
  z.gradientIsSimple = gradientRamp;
  const auto violations = checkTrapezoid2D(z);
  if (!violations.empty()) {
    if (adjustments)
      adjustments->push_back("primitive " + std::to_string(k) + " repaired (" + describeViolations(violations) + ")");
    z = repairTrapezoid2D(z);
  }
  const float values[9] = {z.value.lowerLeft, z.value.lowerRight, z.value.upperLeft, z.value.upperRight,
                           z.value.height, z.gradientLowerLeft, z.gradientLowerRight, z.gradientUpperLeft,
                           z.gradientUpperRight};
  std::copy(values, values + 9, o);
}

} // namespace

int rampFlagsPerPrimitive(int stride) { return stride == Trapezoid2D::kParameterCount ? 2 : 1; }

std::vector<float> meanSliders(const PcaModel& m) {
  std::vector<float> s(m.numEigenvectors, 0.5f);
  for (int j = 0; j < m.numEigenvectors; ++j) {
    const double span = m.finalDataMaxs[j] - m.finalDataMins[j];
    if (span > 0.0) s[j] = static_cast<float>(std::clamp(-m.finalDataMins[j] / span, 0.0, 1.0));
  }
  return s;
}

std::vector<double> projectOntoModel(const PcaModel& m, const std::vector<float>& tf, int k) {
  if (tf.size() != static_cast<size_t>(m.numParams) || m.mean.size() != tf.size()) {
    throw Error("PCA projection: the TF has " + std::to_string(tf.size()) + " parameters, the model " +
                std::to_string(m.numParams));
  }
  if (k < 0 || static_cast<size_t>(k) > m.eigenvalues.size()) {
    throw Error("PCA projection: " + std::to_string(k) + " components asked, the model has " +
                std::to_string(m.eigenvalues.size()));
  }
  std::vector<double> v(k, 0.0);
  for (int c = 0; c < k; ++c) {
    const double* u = &m.eigenvectors[static_cast<size_t>(c) * m.numParams];
    double dot = 0.0;
    for (int i = 0; i < m.numParams; ++i) dot += u[i] * (static_cast<double>(tf[i]) - m.mean[i]);
    v[c] = dot;
  }
  return v;
}

std::vector<float> reconstructFromCoefficients(const PcaModel& m, const std::vector<double>& v,
                                               const std::vector<bool>& ramps, std::vector<std::string>* adjustments) {
  checkRamps(m, ramps);
  if (v.size() > m.eigenvalues.size() || m.mean.size() != static_cast<size_t>(m.numParams)) {
    throw Error("PCA output: " + std::to_string(v.size()) + " coefficients for a model with " +
                std::to_string(m.eigenvalues.size()) + " eigenvectors");
  }
  std::vector<double> t(m.mean);
  for (size_t c = 0; c < v.size(); ++c) {
    const double* u = &m.eigenvectors[c * m.numParams];
    for (int i = 0; i < m.numParams; ++i) t[i] += v[c] * u[i];
  }
  std::vector<float> out(t.size());
  if (m.stride == Trapezoid2D::kParameterCount) {
    for (size_t k = 0; k * 2 < ramps.size(); ++k)
      rebuildPrimitive2D(m, k, &t[k * 9], ramps[2 * k], ramps[2 * k + 1], &out[k * 9], adjustments);
    return out;
  }
  for (size_t k = 0; k < ramps.size(); ++k) {
    const double* q = &t[k * Trapezoid::kParameterCount];
    Trapezoid z;
    z.isSimple = ramps[k];
    z.lowerLeft = static_cast<float>(q[0]);
    z.lowerRight = static_cast<float>(q[1]);
    z.upperLeft = static_cast<float>(q[2]);
    z.upperRight = static_cast<float>(q[3]);
    const double limited = std::clamp(q[4], m.minHeight, m.maxHeight);
    if (limited != q[4] && adjustments) {
      adjustments->push_back("trapezoid " + std::to_string(k) + ": height " + number(q[4]) + " limited to " +
                             number(limited) + " (stored heights span [" + number(m.minHeight) + ", " +
                             number(m.maxHeight) + "])");
    }
    z.height = static_cast<float>(limited);
    const auto violations = checkTrapezoid(z);
    if (!violations.empty()) {
      if (adjustments)
        adjustments->push_back("trapezoid " + std::to_string(k) + " repaired (" + describeViolations(violations) + ")");
      z = repairTrapezoid(z);
    }
    float* o = &out[k * Trapezoid::kParameterCount];
    o[0] = z.lowerLeft;
    o[1] = z.lowerRight;
    o[2] = z.upperLeft;
    o[3] = z.upperRight;
    o[4] = z.height;
  }
  return out;
}

PcaOutput pcaOutput(const PcaModel& m, const std::vector<float>& sliders, const std::vector<bool>& ramps) {
  if (m.numEigenvectors <= 0) throw Error("PCA output: the model has no components (" + m.status + ")");
  if (sliders.size() != static_cast<size_t>(m.numEigenvectors)) {
    throw Error("PCA output: " + std::to_string(sliders.size()) + " slider values, the model keeps " +
                std::to_string(m.numEigenvectors) + " components");
  }
  for (size_t j = 0; j < sliders.size(); ++j) {
    if (!(sliders[j] >= 0.0f && sliders[j] <= 1.0f)) {
      throw Error("PCA output: sliders[" + std::to_string(j) + "] = " + number(sliders[j]) + " is outside [0, 1]");
    }
  }
  checkRamps(m, ramps);
  PcaOutput out;
  out.coefficients.resize(sliders.size());
  for (size_t j = 0; j < sliders.size(); ++j) {
    out.coefficients[j] = m.finalDataMins[j] + sliders[j] * (m.finalDataMaxs[j] - m.finalDataMins[j]);
  }
  out.parameters = reconstructFromCoefficients(m, out.coefficients, ramps, &out.adjustments);
  return out;
}

} // namespace shapetf
