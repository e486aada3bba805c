#include <ShapeTF/core/TrapezoidEditing.h>

#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>

namespace shapetf {

const char* partName(TrapezoidPart part) {
  switch (part) {
    case TrapezoidPart::LowerLeft: return "lowerLeft";
    case TrapezoidPart::UpperLeft: return "upperLeft";
    case TrapezoidPart::UpperRight: return "upperRight";
    case TrapezoidPart::LowerRight: return "lowerRight";
    case TrapezoidPart::LeftSlope: return "leftSlope";
    case TrapezoidPart::RightSlope: return "rightSlope";
    case TrapezoidPart::Plateau: return "plateau";
  }
  return "unknown";
}

bool partMovesX(const Trapezoid& t, TrapezoidPart part) {
  if (!t.isSimple) return true;
  return part != TrapezoidPart::UpperRight && part != TrapezoidPart::LowerRight &&
         part != TrapezoidPart::RightSlope;
}

bool partMovesHeight(const Trapezoid&, TrapezoidPart part) {
  return part == TrapezoidPart::UpperLeft || part == TrapezoidPart::UpperRight ||
         part == TrapezoidPart::Plateau;
}

Trapezoid movePart(const Trapezoid& start, TrapezoidPart part, float dx, float dh) {
  Trapezoid t = start;
  if (!partMovesX(start, part)) dx = 0.0f;
  if (!partMovesHeight(start, part)) dh = 0.0f;
  switch (part) {
    case TrapezoidPart::LowerLeft: t.lowerLeft += dx; break;
    case TrapezoidPart::UpperLeft: t.upperLeft += dx; break;
    case TrapezoidPart::UpperRight: t.upperRight += dx; break;
    case TrapezoidPart::LowerRight: t.lowerRight += dx; break;
    case TrapezoidPart::LeftSlope:
      t.lowerLeft += dx;
      t.upperLeft += dx;
      break;
    case TrapezoidPart::RightSlope:
      t.upperRight += dx;
      t.lowerRight += dx;
      break;
    case TrapezoidPart::Plateau:
      t.lowerLeft += dx;
      t.upperLeft += dx;
      if (!start.isSimple) {
        t.upperRight += dx;
        t.lowerRight += dx;
      }
      break;
  }
  t.height += dh;
  return t;
}

bool dragPart(Trapezoid& current, const Trapezoid& start, TrapezoidPart part, float dx, float dh) {
  const Trapezoid proposal = movePart(start, part, dx, dh);
  if (!isValid(proposal)) return false;
  current = proposal;
  return true;
}

Trapezoid toRamp(const Trapezoid& t) {
  Trapezoid r = t;
  r.isSimple = true;
  r.upperRight = 1.0f;
  r.lowerRight = 1.0f;
  return r;
}

Trapezoid fromRamp(const Trapezoid& t) {
  Trapezoid r = t;
  r.isSimple = false;
  r.lowerRight = 1.0f;
  r.upperRight = std::max(r.upperLeft, 1.0f - (r.upperLeft - r.lowerLeft));
  return r;
}

Trapezoid newTrapezoidInView(float visibleStart, float visibleWidth) {
  const float centre = visibleStart + 0.5f * visibleWidth;
  const float half = 0.5f * kNewTrapezoidWidthShare * visibleWidth;
  Trapezoid t;
  t.lowerLeft = std::max(0.0f, centre - half);
  t.lowerRight = std::min(1.0f, centre + half);
  t.upperLeft = centre - 0.5f * half;
  t.upperRight = centre + 0.5f * half;
  t.height = kNewTrapezoidHeight;
  return t;
}

} // namespace shapetf
