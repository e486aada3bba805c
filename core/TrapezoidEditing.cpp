#include <ShapeTF/core/TrapezoidEditing.h>

#include <ShapeTF/core/TrapezoidValidity.h>

#include <algorithm>
#include <cmath>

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

PartLimits partLimits(const Trapezoid& s, TrapezoidPart part) {
  PartLimits l;
  if (partMovesHeight(s, part)) {
    l.dhMin = -s.height;
    l.dhMax = 1.0f - s.height;
  }
  if (!partMovesX(s, part)) return l;
  // Each moving point must stay between its fixed neighbours (or the ends of the range).
  switch (part) {
    case TrapezoidPart::LowerLeft:
      l.dxMin = -s.lowerLeft;
      l.dxMax = s.upperLeft - s.lowerLeft;
      break;
    case TrapezoidPart::UpperLeft:
      l.dxMin = s.lowerLeft - s.upperLeft;
      l.dxMax = s.upperRight - s.upperLeft;
      break;
    case TrapezoidPart::UpperRight:
      l.dxMin = s.upperLeft - s.upperRight;
      l.dxMax = s.lowerRight - s.upperRight;
      break;
    case TrapezoidPart::LowerRight:
      l.dxMin = s.upperRight - s.lowerRight;
      l.dxMax = 1.0f - s.lowerRight;
      break;
    case TrapezoidPart::LeftSlope:
      l.dxMin = -s.lowerLeft;
      l.dxMax = s.upperRight - s.upperLeft;
      break;
    case TrapezoidPart::RightSlope:
      l.dxMin = s.upperLeft - s.upperRight;
      l.dxMax = 1.0f - s.lowerRight;
      break;
    case TrapezoidPart::Plateau:
      l.dxMin = -s.lowerLeft;
      l.dxMax = s.isSimple ? 1.0f - s.upperLeft : 1.0f - s.lowerRight;
      break;
  }
  return l;
}

Trapezoid projectPart(const Trapezoid& start, TrapezoidPart part, float dx, float dh) {
  if (!isValid(start)) return start;
  const PartLimits l = partLimits(start, part);
  dx = std::isfinite(dx) ? std::clamp(dx, l.dxMin, l.dxMax) : 0.0f;
  dh = std::isfinite(dh) ? std::clamp(dh, l.dhMin, l.dhMax) : 0.0f;
  Trapezoid t = movePart(start, part, dx, dh);
  if (isValid(t)) return t;
  // At a limit, start + (limit - start) can miss the limit by a rounding step: pin the moved
  // points to the fixed ones they reached (the fixed points stay exactly where they were).
  bool moved[4] = {false, false, false, false};
  switch (part) {
    case TrapezoidPart::LowerLeft: moved[0] = true; break;
    case TrapezoidPart::UpperLeft: moved[1] = true; break;
    case TrapezoidPart::UpperRight: moved[2] = true; break;
    case TrapezoidPart::LowerRight: moved[3] = true; break;
    case TrapezoidPart::LeftSlope: moved[0] = moved[1] = true; break;
    case TrapezoidPart::RightSlope: moved[2] = moved[3] = true; break;
    case TrapezoidPart::Plateau:
      moved[0] = moved[1] = true;
      moved[2] = moved[3] = !start.isSimple;
      break;
  }
  for (int i = 0; i < 4; ++i) moved[i] = moved[i] && partMovesX(start, part);
  float v[4] = {t.lowerLeft, t.upperLeft, t.upperRight, t.lowerRight};
  for (int i = 3; i >= 0; --i)
    if (moved[i]) v[i] = std::min(v[i], i == 3 ? 1.0f : v[i + 1]);
  for (int i = 0; i < 4; ++i)
    if (moved[i]) v[i] = std::max(v[i], i == 0 ? 0.0f : v[i - 1]);
  t.lowerLeft = v[0];
  t.upperLeft = v[1];
  t.upperRight = v[2];
  t.lowerRight = v[3];
  t.height = std::clamp(t.height, 0.0f, 1.0f);
  return isValid(t) ? t : start;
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
