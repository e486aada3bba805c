#include <ShapeTF/core/ColorBarEditing.h>

#include <cmath>

namespace shapetf {

bool dragColorPosition(ColorBar& bar, int index, float startPosition, float dx) {
  const int n = static_cast<int>(bar.positions.size());
  if (index < 0 || index >= n) return false;
  const float p = startPosition + dx;
  if (!std::isfinite(p) || p < 0.0f || p > 1.0f) return false;
  if (index > 0 && p < bar.positions[index - 1]) return false;
  if (index + 1 < n && p > bar.positions[index + 1]) return false;
  bar.positions[index] = p;
  return true;
}

} // namespace shapetf
