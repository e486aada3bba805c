#include <ShapeTF/core/ReferenceCompositor.h>

#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/CubicSampling.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RayCastView.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shapetf {
namespace {

float minSpacing(const Volume& v) { return std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2])); }

// Blinn-Phong with a headlight as Compositing.h defines it, on a premultiplied colour; `toEye` is
// the unit vector to the viewer.
Rgba shade(const Volume& volume, Vec3 t, Rgba c, Vec3 toEye, const ShadingParameters& s, Interpolation interpolation) {
  Vec3 g;
  const Vec3 cubic = interpolation == Interpolation::Cubic ? gradientCubic(volume, t) : Vec3{};
  for (int a = 0; a < 3; ++a) {
    const float spacing = volume.spacing[static_cast<std::size_t>(a)];
    if (interpolation == Interpolation::Cubic) {
      g[a] = cubic[a] / spacing;
      continue;
    }
    Vec3 step;
    step[a] = 1.0f / static_cast<float>(volume.dims[static_cast<std::size_t>(a)]);
    g[a] = (sampleTrilinear(volume, t + step) - sampleTrilinear(volume, t - step)) / (2.0f * spacing);
  }
  // Stored values are compared in normalized 16-bit units, as the GL texture holds them.
  g = g * (1.0f / 65535.0f);
  if (length(g) < s.gradientThreshold) return c;
  const float nl = std::fabs(dot(normalize(g), toEye));
  const float light = s.ambient + s.diffuse * nl;
  const float spec = s.specular * std::pow(nl, s.shininess) * c.a;
  return {std::min(c.a, c.r * light + spec), std::min(c.a, c.g * light + spec), std::min(c.a, c.b * light + spec), c.a};
}

} // namespace

float sampleTrilinear(const Volume& volume, Vec3 t) {
  int i0[3], i1[3];
  float f[3];
  for (int a = 0; a < 3; ++a) {
    const int n = volume.dims[static_cast<std::size_t>(a)];
    const float u = t[a] * static_cast<float>(n) - 0.5f;
    const float fl = std::floor(u);
    f[a] = u - fl;
    i0[a] = std::clamp(static_cast<int>(fl), 0, n - 1);
    i1[a] = std::clamp(static_cast<int>(fl) + 1, 0, n - 1);
  }
  auto at = [&](int x, int y, int z) { return static_cast<float>(volume.at(x, y, z)); };
  const float c00 = at(i0[0], i0[1], i0[2]) * (1 - f[0]) + at(i1[0], i0[1], i0[2]) * f[0];
  const float c10 = at(i0[0], i1[1], i0[2]) * (1 - f[0]) + at(i1[0], i1[1], i0[2]) * f[0];
  const float c01 = at(i0[0], i0[1], i1[2]) * (1 - f[0]) + at(i1[0], i0[1], i1[2]) * f[0];
  const float c11 = at(i0[0], i1[1], i1[2]) * (1 - f[0]) + at(i1[0], i1[1], i1[2]) * f[0];
  const float c0 = c00 * (1 - f[1]) + c10 * f[1];
  const float c1 = c01 * (1 - f[1]) + c11 * f[1];
  return c0 * (1 - f[2]) + c1 * f[2];
}

std::vector<std::uint8_t> compositeReference(const Volume& volume, const Classification& table,
                                             const SlicePlanes& planes, CompositingMode mode,
                                             const ShadingParameters& shading, const ReferenceView& view,
                                             Rgb background) {
  return compositeReference(volume, table, planes, mode, shading, view, background, ReferenceOptions{});
}

std::vector<std::uint8_t> compositeReference(const Volume& volume, const Classification& table,
                                             const SlicePlanes& planes, CompositingMode mode,
                                             const ShadingParameters& shading, const ReferenceView& view,
                                             Rgb background, const ReferenceOptions& options) {
  const std::size_t pixels = static_cast<std::size_t>(std::max(0, view.width)) * static_cast<std::size_t>(std::max(0, view.height));
  if (options.backgroundImage && options.backgroundImage->size() != pixels * 3) {
    throw Error("compositeReference: the background image has " + std::to_string(options.backgroundImage->size()) +
                " bytes, the view needs " + std::to_string(pixels * 3));
  }
  std::vector<std::uint8_t> image(pixels * 3);
  const bool drawable = !volume.empty() && !table.empty() && !planes.distances.empty();
  const Box box = volumeBox(volume);
  const LutIndexMap map = lutIndexMap(table, volume);
  const float reference = options.referenceThickness > 0.0f ? options.referenceThickness : minSpacing(volume);
  const float planeCount = static_cast<float>(planes.distances.size());
  const Vec3 n = planes.normal;
  const Classification2D* table2D =
      options.gradient && table.gradientTable && !table.gradientTable->empty() && options.gradient->dims == volume.dims
          ? table.gradientTable.get()
          : nullptr;
  // One sample's classification, in 1D or 2D.
  const bool cubic = options.interpolation == Interpolation::Cubic;
  auto sample = [&](Vec3 tc) { return cubic ? sampleCubic(volume, tc) : sampleTrilinear(volume, tc); };
  auto classifyAt = [&](Vec3 tc) {
    const double x = map(sample(tc));
    if (!table2D) return classify(table, x);
    const double m = options.gradient->valueOffset + static_cast<double>(options.gradient->valueScale) * sampleTrilinear(*options.gradient, tc);
    return classify2D(*table2D, x, m);
  };
  const bool pre = mode == CompositingMode::Alpha && options.classification == ClassificationMode::PreIntegrated && !table2D;
  // Only the exact integrals are used (slab()), so the smallest grid will do.
  const PreIntegratedTable integrals(pre ? table : Classification{}, 0.0, 1.0, PreIntegratedTable::kMinSize);
  auto inside = [&box](Vec3 p) {
    return !(p.x < box.min.x || p.x > box.max.x || p.y < box.min.y || p.y > box.max.y || p.z < box.min.z || p.z > box.max.z);
  };
  auto clipped = [&options](Vec3 p) {
    for (const auto& c : options.clipPlanes)
      if (c[0] * p.x + c[1] * p.y + c[2] * p.z + c[3] < 0.0f) return true;
    return false;
  };
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      float C[4] = {0, 0, 0, 0};
      if (drawable) {
        const Ray ray = view.rayThroughPixel(x, y);
        const float cosine = dot(n, ray.direction);
        const float limit = options.depthLimit ? options.depthLimit(x, y) : std::numeric_limits<float>::infinity();
        if (cosine != 0.0f) {
          const Vec3 unitDir = normalize(ray.direction);
          const float distance = planes.spacing / std::fabs(dot(n, unitDir));
          const float ratio = distance / reference;
          // The ray's stretch inside the box, for clipping pre-integrated slabs.
          float tIn = -std::numeric_limits<float>::infinity(), tOut = std::numeric_limits<float>::infinity();
          for (int a = 0; a < 3; ++a) {
            if (unitDir[a] == 0.0f) {
              if (ray.origin[a] < box.min[a] || ray.origin[a] > box.max[a]) tOut = -std::numeric_limits<float>::infinity();
              continue;
            }
            float u = (box.min[a] - ray.origin[a]) / unitDir[a], w = (box.max[a] - ray.origin[a]) / unitDir[a];
            if (u > w) std::swap(u, w);
            tIn = std::max(tIn, u);
            tOut = std::min(tOut, w);
          }
          const Vec3 origin = ray.origin;
          const float step = 1.0f / dot(n, unitDir);
          const float shift = pre && options.jitter ? (jitterOffset(x, y) - 0.5f) * distance : 0.0f;
          for (float d : planes.distances) {
            const float t = (d - dot(n, ray.origin)) / cosine;
            const Vec3 p = ray.origin + ray.direction * t;
            // Pre-integrated: the slab [s - distance / 2, s + distance / 2] along the unit ray.
            const float s = (d - dot(n, origin)) * step + shift;
            const float s0 = std::max(s - 0.5f * distance, tIn), s1 = std::min(s + 0.5f * distance, tOut);
            if (pre ? !(s1 > s0) : !inside(p)) continue;
            if (t >= limit || clipped(p)) continue;
            const Vec3 tc = textureCoordinate(box, p);
            if (mode == CompositingMode::Alpha) {
              Rgba c;
              if (pre) {
                const int m = std::max(1, options.subSlabs);
                const float part = (s1 - s0) / static_cast<float>(m);
                double previous = map(sample(textureCoordinate(box, origin + unitDir * s0)));
                for (int i = 1; i <= m; ++i) {
                  const double next = map(sample(textureCoordinate(box, origin + unitDir * (s0 + part * i))));
                  const Rgba q = integrals.slab(previous, next, part / reference);
                  c = {c.r + (1 - c.a) * q.r, c.g + (1 - c.a) * q.g, c.b + (1 - c.a) * q.b, c.a + (1 - c.a) * q.a};
                  previous = next;
                }
              } else {
                const Rgba sample = classifyAt(tc);
                const float a = correctOpacity(sample.a, ratio);
                c = {sample.r * a, sample.g * a, sample.b * a, a};
              }
              if (shading.enabled && c.a > 0.0f) c = shade(volume, tc, c, unitDir * -1.0f, shading, options.interpolation);
              C[0] = c.r + (1 - c.a) * C[0];
              C[1] = c.g + (1 - c.a) * C[1];
              C[2] = c.b + (1 - c.a) * C[2];
              C[3] = c.a + (1 - c.a) * C[3];
            } else {
              const Rgba c = classifyAt(tc);
              if (mode == CompositingMode::Mip) {
                C[0] = std::max(C[0], c.r * c.a);
                C[1] = std::max(C[1], c.g * c.a);
                C[2] = std::max(C[2], c.b * c.a);
                C[3] = std::max(C[3], c.a);
              } else {
                C[0] += c.r * c.a / planeCount;
                C[1] += c.g * c.a / planeCount;
                C[2] += c.b * c.a / planeCount;
                C[3] += c.a / planeCount;
              }
            }
          }
        }
      }
      const std::size_t at = (static_cast<std::size_t>(y) * view.width + x) * 3;
      float bg[3] = {background.r, background.g, background.b};
      if (options.backgroundImage)
        for (int i = 0; i < 3; ++i) bg[i] = (*options.backgroundImage)[at + static_cast<std::size_t>(i)] / 255.0f;
      for (int i = 0; i < 3; ++i) {
        const float v = std::clamp(C[i] + (1.0f - std::min(C[3], 1.0f)) * bg[i], 0.0f, 1.0f);
        image[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
      }
    }
  }
  return image;
}

double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  if (a.size() != b.size() || a.empty()) {
    throw Error("psnr: images of " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                " bytes cannot be compared (sizes must be equal and non-zero)");
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    sum += d * d;
  }
  if (sum == 0.0) return std::numeric_limits<double>::infinity();
  const double mse = sum / static_cast<double>(a.size());
  return 10.0 * std::log10(255.0 * 255.0 / mse);
}

} // namespace shapetf
