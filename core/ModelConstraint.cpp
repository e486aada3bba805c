#include <ShapeTF/core/ModelConstraint.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PcaOutput.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shapetf {
namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", v);
  return buffer;
}

} // namespace

double distanceToModelSubspace(const PcaModel& m, const std::vector<float>& params) {
  const int p = m.numParams;
  if (static_cast<int>(params.size()) != p || static_cast<int>(m.mean.size()) != p)
    throw Error("model distance: the TF has " + std::to_string(params.size()) + " parameters, the model " +
                std::to_string(p));
  std::vector<double> r(p);
  for (int i = 0; i < p; ++i) r[i] = params[i] - m.mean[i];
  for (int c = 0; c < m.numEigenvectors; ++c) {
    const double* e = &m.featureVector[static_cast<size_t>(c) * p];
    double dot = 0.0;
    for (int i = 0; i < p; ++i) dot += e[i] * r[i];
    for (int i = 0; i < p; ++i) r[i] -= dot * e[i];
  }
  double sum = 0.0;
  for (double x : r) sum += x * x;
  return std::sqrt(sum);
}

ModelConstraint constrainToModel(const PcaModel& m, const std::vector<float>& params, const std::vector<bool>& ramps) {
  if (m.numEigenvectors <= 0) throw Error("model constraint: the model keeps no components (" + m.status + ")");
  ModelConstraint out;
  out.distanceBefore = distanceToModelSubspace(m, params);
  const std::vector<double> v = projectOntoModel(m, params, m.numEigenvectors);
  for (int c = 0; c < m.numEigenvectors; ++c) {
    const double lo = m.finalDataMins[c];
    const double hi = m.finalDataMaxs[c];
    const double limited = std::clamp(v[c], lo, hi);
    if (limited != v[c])
      out.adjustments.push_back("coefficient " + std::to_string(c + 1) + " " + number(v[c]) + " limited to the stored range [" +
                                number(lo) + ", " + number(hi) + "]");
    out.sliders.push_back(hi > lo ? static_cast<float>((limited - lo) / (hi - lo)) : 0.0f);
  }
  const PcaOutput o = pcaOutput(m, out.sliders, ramps);
  out.parameters = o.parameters;
  out.adjustments.insert(out.adjustments.end(), o.adjustments.begin(), o.adjustments.end());
  out.distanceAfter = distanceToModelSubspace(m, out.parameters);
  double sum = 0.0;
  for (size_t i = 0; i < params.size(); ++i) sum += (static_cast<double>(out.parameters[i]) - params[i]) * (out.parameters[i] - params[i]);
  out.moved = std::sqrt(sum);
  return out;
}

} // namespace shapetf
