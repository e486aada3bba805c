#include <ShapeTF/core/TrapezoidEditing2D.h>

#include <cmath>
#include <string>

namespace shapetf {
namespace {

constexpr TrapezoidPart kEdges[4] = {TrapezoidPart::LowerLeft, TrapezoidPart::UpperLeft, TrapezoidPart::UpperRight,
                                     TrapezoidPart::LowerRight};

float finite(float v) { return std::isfinite(v) ? v : 0.0f; }

std::string gradientName(TrapezoidPart p) {
  std::string name = partName(p);
  name[0] = static_cast<char>(name[0] - 'a' + 'A');
  return "gradient" + name;
}

} // namespace

PlaneHandle planeHandle(int i) {
  using K = PlaneHandleKind;
  using P = TrapezoidPart;
  if (i >= 0 && i < 4) return {K::ValueEdge, kEdges[i], P::Plateau};
  if (i >= 4 && i < 8) return {K::GradientEdge, P::Plateau, kEdges[i - 4]};
  if (i >= 8 && i < 12) {
    const int k = i - 8;
    return {K::Corner, k % 2 == 0 ? P::LowerLeft : P::LowerRight, k < 2 ? P::LowerLeft : P::LowerRight};
  }
  if (i >= 12 && i < 16) {
    const int k = i - 12;
    return {K::Corner, k % 2 == 0 ? P::UpperLeft : P::UpperRight, k < 2 ? P::UpperLeft : P::UpperRight};
  }
  return {};
}

int planeHandleIndex(const PlaneHandle& h) {
  for (int i = 0; i < kPlaneHandleCount; ++i)
    if (planeHandle(i) == h) return i;
  return -1;
}

std::string planeHandleName(const PlaneHandle& h) {
  switch (h.kind) {
    case PlaneHandleKind::ValueEdge: return std::string("value edge ") + partName(h.valueEdge);
    case PlaneHandleKind::GradientEdge: return "gradient edge " + gradientName(h.gradientEdge);
    case PlaneHandleKind::Corner: return std::string("corner ") + partName(h.valueEdge) + "/" + gradientName(h.gradientEdge);
    case PlaneHandleKind::Body: break;
  }
  return "body";
}

bool planeHandleMovesValue(const Trapezoid2D& t, const PlaneHandle& h) {
  return h.kind != PlaneHandleKind::GradientEdge && partMovesX(t.value, h.valueEdge);
}

bool planeHandleMovesGradient(const Trapezoid2D& t, const PlaneHandle& h) {
  return h.kind != PlaneHandleKind::ValueEdge && partMovesX(gradientTrapezoid(t), h.gradientEdge);
}

Trapezoid2D projectPlaneHandle(const Trapezoid2D& start, const PlaneHandle& h, float dp, float dq) {
  Trapezoid2D out = start;
  if (h.kind != PlaneHandleKind::GradientEdge) {
    // Heights stay: the plane has no opacity axis (the upper points would otherwise move it).
    out.value = projectPart(start.value, h.valueEdge, finite(dp), 0.0f);
    out.value.height = start.value.height;
  }
  if (h.kind != PlaneHandleKind::ValueEdge) out = projectGradientPart(out, h.gradientEdge, dq);
  return out;
}

Trapezoid2D projectGradientPart(const Trapezoid2D& start, TrapezoidPart part, float dq) {
  Trapezoid2D out = start;
  setGradientTrapezoid(out, projectPart(gradientTrapezoid(start), part, finite(dq), 0.0f));
  return out;
}

} // namespace shapetf
