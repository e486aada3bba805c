#include "EditorReadout.h"

#include <cstdio>

namespace shapetf::internal {

std::string axisValueText(const TransferFunction& tf, AxisUnits units, double p) {
  const double value = toAxisValue(tf, units, p);
  char text[48];
  if (units == AxisUnits::Normalized) std::snprintf(text, sizeof text, "%.3f", value);
  else std::snprintf(text, sizeof text, units == AxisUnits::Hounsfield ? "%.0f HU" : "%.0f", value);
  return text;
}

std::string describePart(const TransferFunction& tf, AxisUnits units, int index, TrapezoidPart part) {
  if (index < 0 || index >= static_cast<int>(tf.trapezoids.size())) return "";
  const Trapezoid& t = tf.trapezoids[index];
  std::string out = std::string(partName(part)) + " of #" + std::to_string(index) + ": ";
  auto at = [&](float p) { return axisValueText(tf, units, p); };
  switch (part) {
    case TrapezoidPart::LowerLeft: out += at(t.lowerLeft); break;
    case TrapezoidPart::UpperLeft: out += at(t.upperLeft); break;
    case TrapezoidPart::UpperRight: out += at(t.upperRight); break;
    case TrapezoidPart::LowerRight: out += at(t.lowerRight); break;
    case TrapezoidPart::LeftSlope: out += at(t.lowerLeft) + " .. " + at(t.upperLeft); break;
    case TrapezoidPart::RightSlope: out += at(t.upperRight) + " .. " + at(t.lowerRight); break;
    case TrapezoidPart::Plateau: out += at(t.upperLeft) + " .. " + at(t.upperRight); break;
  }
  if (partMovesHeight(t, part)) {
    char h[32];
    std::snprintf(h, sizeof h, ", height %.2f", t.height);
    out += h;
  }
  return out;
}

std::string pointerText(const TransferFunction& tf, AxisUnits units, double p, float opacity) {
  char text[32];
  std::snprintf(text, sizeof text, ", opacity %.2f", opacity);
  return axisValueText(tf, units, p) + text;
}

} // namespace shapetf::internal
