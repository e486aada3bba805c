#include <ShapeTF/core/ReferenceRayCaster.h>

#include <ShapeTF/core/CubicSampling.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/ReferenceCompositor.h>
#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cmath>

namespace shapetf {

Rgba shadeReference(const Volume& volume, Vec3 t, Rgba c, Vec3 toEye, const ShadingParameters& s,
                    Interpolation interpolation) {
  Vec3 g;
  const Vec3 cubic = interpolation == Interpolation::Cubic ? gradientCubic(volume, t) : Vec3{};
  for (int a = 0; a < 3; ++a) {
    if (interpolation == Interpolation::Cubic) {
      g[a] = cubic[a] / volume.spacing[static_cast<std::size_t>(a)];
      continue;
    }
    Vec3 step;
    step[a] = 1.0f / static_cast<float>(volume.dims[static_cast<std::size_t>(a)]);
    g[a] = (sampleTrilinear(volume, t + step) - sampleTrilinear(volume, t - step)) /
           (2.0f * volume.spacing[static_cast<std::size_t>(a)]);
  }
  // In normalized 16-bit units, as the slicer's texture holds them, so the threshold means the same.
  g = g * (1.0f / 65535.0f);
  if (length(g) < s.gradientThreshold) return c;
  const float nl = std::fabs(dot(normalize(g), toEye));
  const float light = s.ambient + s.diffuse * nl;
  const float spec = s.specular * std::pow(nl, s.shininess);
  return {std::min(1.0f, c.r * light + spec), std::min(1.0f, c.g * light + spec), std::min(1.0f, c.b * light + spec), c.a};
}

std::vector<std::uint8_t> rayCastReference(const Volume& volume, const Classification& table, const RayCastParameters& p,
                                           const RayCastView& view, Rgb background) {
  const int w = std::max(0, view.width), h = std::max(0, view.height);
  std::vector<std::uint8_t> image(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  const bool drawable = !volume.empty() && !table.empty();
  const Box box = volumeBox(volume);
  const LutIndexMap map = lutIndexMap(table, volume);
  const float voxel = std::min(volume.spacing[0], std::min(volume.spacing[1], volume.spacing[2]));
  const bool pre = drawable && p.mode == CompositingMode::Alpha && p.classification == ClassificationMode::PreIntegrated;
  PreIntegratedTable integrals;
  if (pre) {
    const PositionRange range = storedValuePositions(table, volume);
    integrals = PreIntegratedTable(table, range.min, range.max,
                                   PreIntegratedTable::chooseSize(range.max - range.min, p.preIntegrationQuality));
  }
  const EdgeRefinement edges = edgeRefinementSteps(p, table.size());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      double C[4] = {0, 0, 0, 0};
      const RaySegment s = drawable ? raySegment(view, box, voxel, p, x, y) : RaySegment{};
      const Vec3 toEye = s.direction * -1.0f;
      // The table position at sample parameter u (sample k at u = k), and its texture coordinate.
      auto sampleAt = [&](float u, Vec3& tc) {
        tc = textureCoordinate(box, s.origin + s.direction * (s.first + u * s.step));
        return map(p.interpolation == Interpolation::Cubic ? sampleCubic(volume, tc) : sampleTrilinear(volume, tc));
      };
      // ALPHA: the slab from `front` to `back` (pre-integrated) or the sample at `back` (post),
      // `ratio` reference thicknesses long, shaded at tc.
      auto composite = [&](double front, double back, float ratio, Vec3 tc) {
        Rgba c;
        double a = 0.0; // pre-integrated: the slab's opacity
        if (pre) {
          const Rgba q = integrals.lookup(front, back, ratio);
          if (!(q.a > 0.0f)) return;
          c = {q.r / q.a, q.g / q.a, q.b / q.a, q.a};
          a = q.a;
        } else {
          c = classify(table, back);
          if (c.a <= 0.0f) return;
        }
        if (p.shading.enabled) c = shadeReference(volume, tc, c, toEye, p.shading, p.interpolation);
        if (pre) {
          const double t = 1.0 - C[3];
          C[0] += t * c.r * a;
          C[1] += t * c.g * a;
          C[2] += t * c.b * a;
          C[3] += t * a;
          return;
        }
        const double t = (1.0 - C[3]) * correctOpacity(c.a, ratio);
        C[0] += t * c.r;
        C[1] += t * c.g;
        C[2] += t * c.b;
        C[3] += t;
      };
      double previous = 0.0;
      for (int k = 0; k < s.count; ++k) {
        Vec3 tc;
        const double position = sampleAt(static_cast<float>(k), tc);
        if (p.mode == CompositingMode::Alpha) {
          // The step from the previous sample (none before sample 0: front = back), split into
          // sub-steps where it crosses a steep edge (core/RayCastView.h).
          const double front = k > 0 ? previous : position;
          previous = position;
          // Pre-integrated, only a step whose slab is not transparent (core/RayCastView.h).
          const bool visible = !pre || integrals.lookup(front, position, s.opacityRatio).a > 0.0f;
          // A pre-integrated slab is shaded at its middle, a post-classified sample at itself.
          auto shadingPoint = [&](float from, float to, Vec3 at) {
            return pre && to > from ? textureCoordinate(box, s.origin + s.direction * (s.first + 0.5f * (from + to) * s.step)) : at;
          };
          const float kb = static_cast<float>(k - 1), kf = static_cast<float>(k);
          if (k > 0 && edges.steps > 1 && std::fabs(position - front) > edges.span && visible) {
            const float subStep = 1.0f / static_cast<float>(edges.steps);
            double f = front;
            for (int i = 1; i <= edges.steps; ++i) {
              Vec3 sub = tc;
              const float u = kb + static_cast<float>(i) * subStep;
              const double b = i == edges.steps ? position : sampleAt(u, sub);
              composite(f, b, s.opacityRatio * subStep, shadingPoint(u - subStep, u, sub));
              f = b;
            }
          } else {
            composite(front, position, s.opacityRatio, k > 0 ? shadingPoint(kb, kf, tc) : tc);
          }
          continue;
        }
        const Rgba c = classify(table, position);
        if (p.mode == CompositingMode::Mip) {
          C[0] = std::max<double>(C[0], c.r * c.a);
          C[1] = std::max<double>(C[1], c.g * c.a);
          C[2] = std::max<double>(C[2], c.b * c.a);
          C[3] = std::max<double>(C[3], c.a);
        } else {
          C[0] += static_cast<double>(c.r * c.a) * s.aipWeight;
          C[1] += static_cast<double>(c.g * c.a) * s.aipWeight;
          C[2] += static_cast<double>(c.b * c.a) * s.aipWeight;
          C[3] += static_cast<double>(c.a) * s.aipWeight;
        }
      }
      const double bg[3] = {background.r, background.g, background.b};
      std::uint8_t* out = &image[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 3];
      for (int i = 0; i < 3; ++i) {
        const double v = std::clamp(C[i] + (1.0 - std::min(C[3], 1.0)) * bg[i], 0.0, 1.0);
        out[i] = static_cast<std::uint8_t>(std::lround(v * 255.0));
      }
    }
  }
  return image;
}

} // namespace shapetf
