#include <ShapeTF/core/ColorBar.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

namespace shapetf {

Rgb colorAt(const ColorBar& bar, float p) {
  const size_t n = std::min(bar.positions.size(), bar.colors.size());
  if (n == 0) return {};
  if (p < bar.positions[0]) return bar.colors[0];
  for (size_t i = 1; i < n; ++i) {
    if (p < bar.positions[i]) {
      const float width = bar.positions[i] - bar.positions[i - 1];
      return lerp(bar.colors[i - 1], bar.colors[i], (p - bar.positions[i - 1]) / width);
    }
  }
  return bar.colors[n - 1];
}

std::vector<std::string> checkColorBar(const ColorBar& bar) {
  std::vector<std::string> problems;
  if (bar.positions.size() != bar.colors.size()) {
    std::ostringstream s;
    s << "the colourbar has " << bar.colors.size() << " colours but " << bar.positions.size()
      << " positions";
    problems.push_back(s.str());
  }
  for (size_t i = 0; i < bar.positions.size(); ++i) {
    const float p = bar.positions[i];
    std::ostringstream s;
    if (!std::isfinite(p) || p < 0.0f || p > 1.0f) {
      s << "colourbar position " << i << " is " << p << ", outside [0, 1]";
      problems.push_back(s.str());
    } else if (i > 0 && p < bar.positions[i - 1]) {
      s << "colourbar position " << i << " (" << p << ") is below position " << i - 1 << " ("
        << bar.positions[i - 1] << "): positions must ascend";
      problems.push_back(s.str());
    }
  }
  return problems;
}

ColorBar repairColorBar(const ColorBar& bar) {
  const size_t n = std::min(bar.positions.size(), bar.colors.size());
  std::vector<size_t> order;
  for (size_t i = 0; i < n; ++i)
    if (std::isfinite(bar.positions[i])) order.push_back(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return bar.positions[a] < bar.positions[b]; });
  ColorBar out;
  for (size_t i : order) {
    out.positions.push_back(std::clamp(bar.positions[i], 0.0f, 1.0f));
    out.colors.push_back(bar.colors[i]);
  }
  return out;
}

} // namespace shapetf
