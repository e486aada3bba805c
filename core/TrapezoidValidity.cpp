#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace shapetf {
namespace {

struct NamedValue {
  const char* name;
  float value;
};

std::string format(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Euclidean projection of a sequence onto the non-decreasing sequences (pool adjacent violators).
void isotonicRegression(float* values, int count) {
  std::vector<double> sums;
  std::vector<int> sizes;
  for (int i = 0; i < count; ++i) {
    sums.push_back(values[i]);
    sizes.push_back(1);
    while (sums.size() > 1 &&
           sums[sums.size() - 2] / sizes[sizes.size() - 2] > sums.back() / sizes.back()) {
      sums[sums.size() - 2] += sums.back();
      sizes[sizes.size() - 2] += sizes.back();
      sums.pop_back();
      sizes.pop_back();
    }
  }
  int index = 0;
  for (size_t block = 0; block < sums.size(); ++block) {
    const float mean = static_cast<float>(sums[block] / sizes[block]);
    for (int k = 0; k < sizes[block]; ++k) values[index++] = mean;
  }
}

} // namespace

std::vector<Violation> checkTrapezoid(const Trapezoid& t) {
  std::vector<Violation> out;
  const NamedValue edges[4] = {{"lowerLeft", t.lowerLeft},
                               {"upperLeft", t.upperLeft},
                               {"upperRight", t.upperRight},
                               {"lowerRight", t.lowerRight}};
  bool allFinite = true;
  for (const auto& e : edges) {
    if (!std::isfinite(e.value)) {
      out.push_back({e.name, std::string(e.name) + " is " + format(e.value) + ", not a finite number"});
      allFinite = false;
    } else if (e.value < 0.0f || e.value > 1.0f) {
      out.push_back({e.name, std::string(e.name) + " " + format(e.value) + " is outside [0, 1]"});
    }
  }
  if (allFinite) {
    for (int i = 0; i + 1 < 4; ++i) {
      if (edges[i].value > edges[i + 1].value) {
        out.push_back({edges[i + 1].name, std::string(edges[i].name) + " " + format(edges[i].value) +
                                              " > " + edges[i + 1].name + " " + format(edges[i + 1].value)});
      }
    }
  }
  if (t.isSimple && (t.upperRight != 1.0f || t.lowerRight != 1.0f) && allFinite) {
    out.push_back({"upperRight", "a ramp (isSimple) needs upperRight = lowerRight = 1, has " +
                                     format(t.upperRight) + " and " + format(t.lowerRight)});
  }
  if (!std::isfinite(t.height)) {
    out.push_back({"height", "height is " + format(t.height) + ", not a finite number"});
  } else if (t.height < 0.0f || t.height > 1.0f) {
    out.push_back({"height", "height " + format(t.height) + " is outside [0, 1]"});
  }
  return out;
}

Trapezoid repairTrapezoid(const Trapezoid& t) {
  if (isValid(t)) return t;
  Trapezoid r = t;
  float edges[4] = {t.lowerLeft, t.upperLeft, t.upperRight, t.lowerRight};
  for (int i = 0; i < 4; ++i) {
    if (std::isfinite(edges[i])) continue;
    float replacement = 0.5f;
    for (int d = 1; d < 4; ++d) {
      if (i - d >= 0 && std::isfinite(edges[i - d])) { replacement = edges[i - d]; break; }
      if (i + d < 4 && std::isfinite(edges[i + d])) { replacement = edges[i + d]; break; }
    }
    edges[i] = replacement;
  }
  int free = 4;
  if (t.isSimple) {
    edges[2] = edges[3] = 1.0f;
    free = 2;
  }
  isotonicRegression(edges, free);
  for (float& e : edges) e = std::clamp(e, 0.0f, 1.0f);
  r.lowerLeft = edges[0];
  r.upperLeft = edges[1];
  r.upperRight = edges[2];
  r.lowerRight = edges[3];
  r.height = std::isfinite(t.height) ? std::clamp(t.height, 0.0f, 1.0f) : 0.0f;
  return r;
}

std::string describeViolations(const std::vector<Violation>& violations) {
  std::string line;
  for (const auto& v : violations) {
    if (!line.empty()) line += "; ";
    line += v.message;
  }
  return line;
}

} // namespace shapetf
