#include <ShapeTF/core/ReferenceCompositor.h>

#include <ShapeTF/core/Error.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shapetf {
namespace {

float minSpacing(const Volume& v) { return std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2])); }

// Blinn-Phong with a headlight as Compositing.h defines it; `toEye` is the unit vector to the viewer.
Rgba shade(const Volume& volume, Vec3 t, Rgba c, Vec3 toEye, const ShadingParameters& s) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 step;
    step[a] = 1.0f / static_cast<float>(volume.dims[static_cast<std::size_t>(a)]);
    g[a] = (sampleTrilinear(volume, t + step) - sampleTrilinear(volume, t - step)) /
           (2.0f * volume.spacing[static_cast<std::size_t>(a)]);
  }
  // Stored values are compared in normalized 16-bit units, as the GL texture holds them.
  g = g * (1.0f / 65535.0f);
  if (length(g) < s.gradientThreshold) return c;
  const float nl = std::fabs(dot(normalize(g), toEye));
  const float light = s.ambient + s.diffuse * nl;
  const float spec = s.specular * std::pow(nl, s.shininess);
  return {std::min(1.0f, c.r * light + spec), std::min(1.0f, c.g * light + spec), std::min(1.0f, c.b * light + spec), c.a};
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
  std::vector<std::uint8_t> image(static_cast<std::size_t>(std::max(0, view.width)) * std::max(0, view.height) * 3);
  const bool drawable = !volume.empty() && !table.empty() && !planes.distances.empty();
  const Box box = volumeBox(volume);
  const LutIndexMap map = lutIndexMap(table, volume);
  const float reference = minSpacing(volume);
  const float planeCount = static_cast<float>(planes.distances.size());
  const Vec3 n = planes.normal;
  for (int y = 0; y < view.height; ++y) {
    for (int x = 0; x < view.width; ++x) {
      float C[4] = {0, 0, 0, 0};
      if (drawable) {
        const Ray ray = view.rayThroughPixel(x, y);
        const float cosine = dot(n, ray.direction);
        if (cosine != 0.0f) {
          const Vec3 unitDir = normalize(ray.direction);
          const float ratio = planes.spacing / std::fabs(dot(n, unitDir)) / reference;
          for (float d : planes.distances) {
            const float t = (d - dot(n, ray.origin)) / cosine;
            const Vec3 p = ray.origin + ray.direction * t;
            if (p.x < box.min.x || p.x > box.max.x || p.y < box.min.y || p.y > box.max.y || p.z < box.min.z ||
                p.z > box.max.z)
              continue;
            const Vec3 tc = textureCoordinate(box, p);
            Rgba c = classify(table, map(sampleTrilinear(volume, tc)));
            if (mode == CompositingMode::Alpha) {
              if (shading.enabled && c.a > 0.0f) c = shade(volume, tc, c, unitDir * -1.0f, shading);
              const float a = correctOpacity(c.a, ratio);
              C[0] = c.r * a + (1 - a) * C[0];
              C[1] = c.g * a + (1 - a) * C[1];
              C[2] = c.b * a + (1 - a) * C[2];
              C[3] = a + (1 - a) * C[3];
            } else if (mode == CompositingMode::Mip) {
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
      const float bg[3] = {background.r, background.g, background.b};
      std::uint8_t* out = &image[(static_cast<std::size_t>(y) * view.width + x) * 3];
      for (int i = 0; i < 3; ++i) {
        const float v = std::clamp(C[i] + (1.0f - std::min(C[3], 1.0f)) * bg[i], 0.0f, 1.0f);
        out[i] = static_cast<std::uint8_t>(std::lround(v * 255.0f));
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
