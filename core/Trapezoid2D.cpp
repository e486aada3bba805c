#include <ShapeTF/core/Trapezoid2D.h>

#include <string>

namespace shapetf {
namespace {

// "lowerLeft" -> "gradientLowerLeft".
std::string gradientName(const std::string& name) {
  if (name.empty()) return "gradient";
  std::string out = "gradient" + name;
  out[8] = static_cast<char>(out[8] - 'a' + 'A');
  return out;
}

// Replaces every 1D position name in a message by its gradient-axis name.
std::string renameFields(std::string message) {
  static const char* const names[] = {"lowerLeft", "upperLeft", "upperRight", "lowerRight"};
  for (const char* n : names) {
    const std::string from(n);
    const std::string to = gradientName(from);
    for (size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
      message.replace(at, from.size(), to);
    }
  }
  size_t at = message.find("a ramp (isSimple)");
  if (at != std::string::npos) message.replace(at, 17, "a gradient ramp (gradientIsSimple)");
  return message;
}

} // namespace

Trapezoid2D fullGradientRange(const Trapezoid& value) {
  Trapezoid2D t;
  t.value = value;
  return t;
}

Trapezoid gradientTrapezoid(const Trapezoid2D& t) {
  Trapezoid g;
  g.lowerLeft = t.gradientLowerLeft;
  g.lowerRight = t.gradientLowerRight;
  g.upperLeft = t.gradientUpperLeft;
  g.upperRight = t.gradientUpperRight;
  g.height = 1.0f;
  g.isSimple = t.gradientIsSimple;
  return g;
}

void setGradientTrapezoid(Trapezoid2D& t, const Trapezoid& g) {
  t.gradientLowerLeft = g.lowerLeft;
  t.gradientLowerRight = g.lowerRight;
  t.gradientUpperLeft = g.upperLeft;
  t.gradientUpperRight = g.upperRight;
  t.gradientIsSimple = g.isSimple;
}

float gradientShape(const Trapezoid2D& t, float q) { return trapezoidAlpha(gradientTrapezoid(t), q); }

float trapezoid2DAlpha(const Trapezoid2D& t, float p, float q) {
  return trapezoidAlpha(t.value, p) * gradientShape(t, q);
}

bool coversFullGradientRange(const Trapezoid2D& t) {
  return t.gradientLowerLeft == 0.0f && t.gradientUpperLeft == 0.0f && t.gradientUpperRight == 1.0f &&
         t.gradientLowerRight == 1.0f;
}

std::vector<Violation> checkTrapezoid2D(const Trapezoid2D& t) {
  std::vector<Violation> out = checkTrapezoid(t.value);
  for (const Violation& v : checkTrapezoid(gradientTrapezoid(t))) {
    if (v.field == "height") continue; // fixed at 1, cannot break
    out.push_back({gradientName(v.field), renameFields(v.message)});
  }
  return out;
}

Trapezoid2D repairTrapezoid2D(const Trapezoid2D& t) {
  Trapezoid2D r = t;
  r.value = repairTrapezoid(t.value);
  setGradientTrapezoid(r, repairTrapezoid(gradientTrapezoid(t)));
  return r;
}

} // namespace shapetf
