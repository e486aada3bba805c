// Constrained moves by projection: the plain C++ rule (projectPart) against a brute-force search,
// the editor's drags against projectPart for random jittered drags, and the share of small
// jittered drags that move the TF (the "a hand never moves exactly horizontally").
#include "EditorRig.h"
#include "support/TrapezoidShapes.h"

#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace shapetf;
using shapetf::test::makeTrapezoid;

namespace {

Trapezoid randomTrapezoid(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  float p[4] = {u(rng), u(rng), u(rng), u(rng)};
  std::sort(p, p + 4);
  Trapezoid t;
  t.lowerLeft = p[0];
  t.upperLeft = p[1];
  t.upperRight = p[2];
  t.lowerRight = p[3];
  t.height = rng() % 5 == 0 ? 1.0f : u(rng); // often at the upper limit, as in the issue
  if (rng() % 4 == 0) t = toRamp(t);
  return t;
}

double distance(const Trapezoid& a, const Trapezoid& b) {
  const double d[5] = {a.lowerLeft - b.lowerLeft, a.upperLeft - b.upperLeft, a.upperRight - b.upperRight,
                       a.lowerRight - b.lowerRight, a.height - b.height};
  double s = 0.0;
  for (double x : d) s += x * x;
  return std::sqrt(s);
}

} // namespace

TEST_CASE("projectPart is the nearest valid motion of the part (brute force)", "[editor][projection]") {
  std::mt19937 rng(1313);
  std::uniform_real_distribution<float> move(-0.6f, 0.6f);
  for (int round = 0; round < 150; ++round) {
    const Trapezoid s = randomTrapezoid(rng);
    const auto part = static_cast<TrapezoidPart>(rng() % kTrapezoidPartCount);
    const float dx = move(rng), dh = move(rng);
    const Trapezoid p = projectPart(s, part, dx, dh);
    INFO("part " << partName(part) << " dx " << dx << " dh " << dh);
    REQUIRE(isValid(p));
    // The refusal rule's accepted moves are projectPart's fixed points.
    Trapezoid kept = s;
    if (dragPart(kept, s, part, dx, dh)) CHECK(distance(p, kept) < 1e-6);
    // No valid motion of the part (a grid over the request's neighbourhood) is nearer the request.
    const Trapezoid wanted = movePart(s, part, dx, dh);
    const double best = distance(p, wanted);
    for (int i = 0; i <= 40; ++i) {
      for (int j = 0; j <= 40; ++j) {
        const Trapezoid c = movePart(s, part, -1.0f + i / 20.0f, -1.0f + j / 20.0f);
        if (isValid(c)) REQUIRE(distance(c, wanted) >= best - 1e-5);
      }
    }
  }
}

TEST_CASE("projectPart: a blocked component never blocks the free one", "[editor][projection]") {
  Trapezoid s;
  s.lowerLeft = 0.2f;
  s.upperLeft = 0.3f;
  s.upperRight = 0.5f;
  s.lowerRight = 0.6f;
  s.height = 1.0f;
  // Right and up at height 1: the height stays, x moves.
  Trapezoid t = projectPart(s, TrapezoidPart::UpperLeft, 0.05f, 0.02f);
  CHECK(t.upperLeft == Approx(0.35f));
  CHECK(t.height == 1.0f);
  t = projectPart(s, TrapezoidPart::Plateau, 0.1f, 0.3f);
  CHECK(t.lowerLeft == Approx(0.3f));
  CHECK(t.lowerRight == Approx(0.7f));
  CHECK(t.height == 1.0f);
  // Past a neighbour: stops exactly at it.
  t = projectPart(s, TrapezoidPart::LowerLeft, 0.5f, 0.0f);
  CHECK(t.lowerLeft == s.upperLeft);
  t = projectPart(s, TrapezoidPart::RightSlope, 0.9f, 0.0f);
  CHECK(t.lowerRight == 1.0f);
  CHECK(t.upperRight == Approx(0.9f));
  // Non-finite requests do not move; an invalid start is returned as it is.
  CHECK(projectPart(s, TrapezoidPart::Plateau, std::nanf(""), INFINITY) == s);
  Trapezoid bad = s;
  bad.height = 2.0f;
  CHECK(projectPart(bad, TrapezoidPart::Plateau, 0.1f, 0.0f) == bad);
  const PartLimits l = partLimits(s, TrapezoidPart::UpperRight);
  CHECK(l.dxMin == Approx(-0.2f));
  CHECK(l.dxMax == Approx(0.1f));
  CHECK(l.dhMin == -1.0f);
  CHECK(l.dhMax == 0.0f);
}

TEST_CASE("random jittered drags: the editor's result is the projection, allowed moves always move",
          "[editor][projection][property]") {
  std::mt19937 rng(20261216);
  std::uniform_int_distribution<int> jitter(-3, 3);
  int motions = 0, mustMove = 0;
  for (int round = 0; round < 12; ++round) {
    TransferFunction tf;
    tf.bitsUsed = 10;
    for (int i = 0; i < 3; ++i) tf.trapezoids.push_back(randomTrapezoid(rng));
    tf.globalColors.positions = {0.0f, 1.0f};
    tf.globalColors.colors = {{0, 0, 0}, {1, 1, 1}};
    test::EditorRig rig(tf);
    for (int drag = 0; drag < 20; ++drag) {
      const int index = static_cast<int>(rng() % 3);
      const auto part = static_cast<TrapezoidPart>(rng() % kTrapezoidPartCount);
      const Trapezoid before = rig.model().trapezoids[index];
      if (before.isSimple && (part == TrapezoidPart::LowerRight || part == TrapezoidPart::RightSlope)) continue;
      const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(index, part));
      rig.press(at);
      const auto grabbed = rig.editor->getLastPressCandidates();
      REQUIRE(!grabbed.empty());
      REQUIRE(grabbed.front().first >= 0);
      const int gi = grabbed.front().first;
      const TrapezoidPart gp = grabbed.front().second;
      const Trapezoid start = rig.model().trapezoids[gi];
      // A hand's path: a direction with jitter on every event.
      const int tx = static_cast<int>(rng() % 161) - 80, ty = static_cast<int>(rng() % 161) - 80;
      const int steps = 4;
      for (int k = 1; k <= steps; ++k) {
        const SbVec2s to(static_cast<short>(at[0] + tx * k / steps + jitter(rng)),
                         static_cast<short>(at[1] + ty * k / steps + jitter(rng)));
        rig.moveTo(to);
        ++motions;
        const float dx = static_cast<float>((to[0] - at[0]) * rig.worldPerPixel());
        const float dy = static_cast<float>((to[1] - at[1]) * rig.worldPerPixel());
        const Trapezoid expected = projectPart(start, gp, dx, dy / 0.5f);
        const Trapezoid got = rig.model().trapezoids[gi];
        INFO("trapezoid " << gi << " part " << partName(gp) << " offset " << to[0] - at[0] << "," << to[1] - at[1]);
        REQUIRE(isValid(got));
        REQUIRE(distance(got, expected) < 2e-4);
        // An allowed component with room (by the refusal rule's own test) always moves the TF.
        const bool roomX = partMovesX(start, gp) && std::abs(to[0] - at[0]) >= 1 &&
                           isValid(movePart(start, gp, std::copysign(1e-4f, dx), 0.0f));
        const bool roomH = partMovesHeight(start, gp) && std::abs(to[1] - at[1]) >= 1 &&
                           isValid(movePart(start, gp, 0.0f, std::copysign(1e-4f, dy)));
        if (roomX || roomH) {
          ++mustMove;
          REQUIRE(got != start);
        }
      }
      rig.release(at);
    }
  }
  CHECK(motions > 800);
  CHECK(mustMove > motions / 2);
}

TEST_CASE("small jittered drags that start on a TF handle move the TF in most cases", "[editor][projection]") {
  // The trial: cta_01-like shapes (one ramp at height 1, narrow trapezoids), drags of
  // +-20 px x +-10 px with a jittered path, fixed seed.
  TransferFunction tf;
  tf.bitsUsed = 12;
  tf.dataMin = -1024;
  tf.dataMax = 3071;
  tf.trapezoids = {makeTrapezoid(0.2f, 0.23f, 0.27f, 0.3f, 0.35f), toRamp(makeTrapezoid(0.45f, 0.55f, 0.9f, 0.95f, 1.0f)),
                   makeTrapezoid(0.37f, 0.3715f, 0.3735f, 0.375f, 0.6f)};
  tf.globalColors.positions = {0.0f, 1.0f};
  tf.globalColors.colors = {{0, 0, 0}, {1, 1, 1}};
  test::EditorRig rig(tf);
  rig.viewport = SbViewportRegion(800, 400);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> dx(-20, 20), dy(-10, 10), jitter(-2, 2);
  int drags = 0, moved = 0, movedByRefusal = 0;
  for (int i = 0; i < 200; ++i) {
    const int index = static_cast<int>(rng() % tf.trapezoids.size());
    const auto part = static_cast<TrapezoidPart>(rng() % kTrapezoidPartCount);
    const TransferFunction before = rig.model();
    if (before.trapezoids[index].isSimple && (part == TrapezoidPart::LowerRight || part == TrapezoidPart::RightSlope))
      continue;
    const SbVec2s at = rig.toPixel(rig.editor->getPartGrabPoint(index, part));
    const int ox = dx(rng), oy = dy(rng);
    rig.press(at);
    const auto grabbed = rig.editor->getLastPressCandidates();
    SbVec2s to = at;
    for (int k = 1; k <= 3; ++k) {
      to = SbVec2s(static_cast<short>(at[0] + ox * k / 3 + jitter(rng)), static_cast<short>(at[1] + oy * k / 3 + jitter(rng)));
      rig.moveTo(to);
    }
    rig.release(to);
    ++drags;
    const bool changed = !(rig.model().trapezoids == before.trapezoids);
    if (changed) ++moved;
    // The same request under the old rule (refused as a whole when any restriction breaks).
    if (!grabbed.empty() && grabbed.front().first >= 0) {
      const Trapezoid s = before.trapezoids[grabbed.front().first];
      Trapezoid kept = s;
      const double wpp = rig.worldPerPixel();
      if (dragPart(kept, s, grabbed.front().second, float((to[0] - at[0]) * wpp), float((to[1] - at[1]) * wpp / 0.5)) &&
          kept != s)
        ++movedByRefusal;
    }
    if (changed) rig.editor->undo.touch(); // each drag from the same shapes
  }
  const double share = double(moved) / drags;
  WARN("jittered small drags (+-20 px, +-10 px, seed 42) that moved the TF: " << moved << " of " << drags << " ("
                                                                                 << share * 100.0
                                                                                 << " %); under the refusal rule "
                                                                                 << movedByRefusal);
  CHECK(share > 0.9);
  CHECK(moved > movedByRefusal);
}
