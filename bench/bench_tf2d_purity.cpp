// bench_tf2d_purity: how well a 2D transfer function (value x gradient magnitude) separates the
// vessels from the bone edges of the CT-angiography phantom, against the best 1D trapezoid
// (docs/tf2d-rendering.md).
//
// The phantom (shapetf::makeHeadPhantomImage) has a label per voxel. For a vessel primitive with
// opacity o per voxel:
//   purity   = sum of o over VESSEL and ANEURYSM voxels / sum of o over all voxels,
//   coverage = share of the VESSEL and ANEURYSM voxels with o > 0.
// A 1D primitive is a trapezoid over HU; a 2D primitive is that trapezoid times a trapezoid over
// the gradient magnitude (HU/mm). For each coverage target the search keeps the primitive of
// highest purity whose coverage reaches the target: 1D over trapezoids on a 10 HU grid (ramps 0 to
// 200 HU), 2D over trapezoids on a 20 HU grid (ramps 0 to 100 HU) times gradient bands on a grid
// of 1/64 of the largest magnitude (the full range included, so 2D can do what 1D does). The
// search runs on value x gradient histograms (1 HU x 1/128 of the largest magnitude); the figures
// printed are then recomputed per voxel with the 2D classification of the renderer
// (core/Classification2D.h: a 4096 x 256 table sampled from the primitive, classify2D() at each
// voxel's value and gradient magnitude).
//
// Usage: bench_tf2d_purity [--size N] [--image PATH]   (N: phantom voxels per axis, default 128;
// PATH: a PNG of the 1D and the 2D primitive side by side, rendered by SoVolumeSlicer)

#include "BenchScene.h"

#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/Classification2D.h>
#include <ShapeTF/core/GradientVolume.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr int kValueBins = 4096; // 1 HU each, HU = bin - 1024
constexpr int kGradientBins = 128;
constexpr int kTableRows = 256;
const double kTargets[] = {0.5, 0.7, 0.8, 0.9};

struct Trap {
  float a = 0, b = 0, c = 0, d = 0; // a <= b <= c <= d
  float operator()(float x) const {
    if (x < a || x > d) return 0.0f;
    if (x < b) return (x - a) / (b - a);
    if (x <= c) return 1.0f;
    return (d - x) / (d - c);
  }
};

struct Primitive {
  Trap value;              // HU
  Trap gradient;           // HU/mm
  bool twoD = false;
  double purity = 0.0, coverage = 0.0;
};

// Per-gradient-row prefix sums over value bins, so a value plateau costs O(1) per row.
struct Joint {
  std::vector<double> all, vessel;       // [g][v]
  std::vector<double> prefixAll, prefixVessel; // [g][v + 1]
  double vessels = 0.0;
};

double plateau(const std::vector<double>& prefix, int g, int lo, int hi) {
  if (hi < lo) return 0.0;
  const std::size_t row = static_cast<std::size_t>(g) * (kValueBins + 1);
  return prefix[row + static_cast<std::size_t>(hi) + 1] - prefix[row + static_cast<std::size_t>(lo)];
}

// For value trapezoid t (integer HU corners): per gradient row, the opacity-weighted sums over all
// and vessel voxels and the vessel voxels reached (o > 0).
void rowSums(const Joint& j, const Trap& t, std::vector<double>& sAll, std::vector<double>& sVes, std::vector<double>& reached) {
  const int a = static_cast<int>(t.a) + 1024, b = static_cast<int>(t.b) + 1024, c = static_cast<int>(t.c) + 1024,
            d = static_cast<int>(t.d) + 1024;
  const int lo = a < b ? a + 1 : a, hi = c < d ? d - 1 : d;
  for (int g = 0; g < kGradientBins; ++g) {
    double all = plateau(j.prefixAll, g, b, c), ves = plateau(j.prefixVessel, g, b, c);
    const std::size_t row = static_cast<std::size_t>(g) * kValueBins;
    for (int v = a + 1; v < b; ++v) {
      const double w = t(static_cast<float>(v - 1024));
      all += w * j.all[row + static_cast<std::size_t>(v)];
      ves += w * j.vessel[row + static_cast<std::size_t>(v)];
    }
    for (int v = c + 1; v < d; ++v) {
      const double w = t(static_cast<float>(v - 1024));
      all += w * j.all[row + static_cast<std::size_t>(v)];
      ves += w * j.vessel[row + static_cast<std::size_t>(v)];
    }
    sAll[static_cast<std::size_t>(g)] = all;
    sVes[static_cast<std::size_t>(g)] = ves;
    reached[static_cast<std::size_t>(g)] = plateau(j.prefixVessel, g, lo, hi);
  }
}

std::vector<Trap> valueTraps(int step, const std::vector<int>& ramps) {
  std::vector<Trap> out;
  for (int b = -200; b <= 1000; b += step)
    for (int c = b; c <= 1000; c += step)
      for (int r1 : ramps)
        for (int r2 : ramps) {
          if (b - r1 < -1024 || c + r2 > 3071) continue;
          out.push_back({static_cast<float>(b - r1), static_cast<float>(b), static_cast<float>(c), static_cast<float>(c + r2)});
        }
  return out;
}

// Gradient bands in bin-centre units: bins [lo, hi] full, a ramp of `fall` bins above.
struct Band {
  int lo, hi, fall;
};

void search(const Joint& j, float binWidth, std::vector<Primitive>& best1D, std::vector<Primitive>& best2D) {
  std::vector<double> sAll(kGradientBins), sVes(kGradientBins), reached(kGradientBins);
  for (const Trap& t : valueTraps(10, {0, 10, 20, 50, 100, 200})) {
    rowSums(j, t, sAll, sVes, reached);
    double all = 0, ves = 0, r = 0;
    for (int g = 0; g < kGradientBins; ++g) all += sAll[g], ves += sVes[g], r += reached[g];
    if (all <= 0.0) continue;
    const double purity = ves / all, coverage = r / j.vessels;
    for (std::size_t k = 0; k < std::size(kTargets); ++k)
      if (coverage >= kTargets[k] && purity > best1D[k].purity) best1D[k] = {t, {}, false, purity, coverage};
  }
  std::vector<Band> bands;
  for (int lo : {0, 1, 2, 4, 8})
    for (int hi = lo; hi < kGradientBins; hi += 2)
      for (int fall : {0, 2, 4, 8}) bands.push_back({lo, hi, fall});
  std::vector<double> qAll(kGradientBins + 1), qVes(kGradientBins + 1), qR(kGradientBins + 1);
  for (const Trap& t : valueTraps(20, {0, 20, 50, 100})) {
    rowSums(j, t, sAll, sVes, reached);
    for (int g = 0; g < kGradientBins; ++g) {
      qAll[g + 1] = qAll[g] + sAll[g];
      qVes[g + 1] = qVes[g] + sVes[g];
      qR[g + 1] = qR[g] + reached[g];
    }
    for (const Band& band : bands) {
      const int hi = std::min(band.hi, kGradientBins - 1);
      double all = qAll[hi + 1] - qAll[band.lo], ves = qVes[hi + 1] - qVes[band.lo];
      double r = qR[hi + 1] - qR[band.lo];
      for (int k = 1; k < band.fall && hi + k < kGradientBins; ++k) {
        const double w = 1.0 - static_cast<double>(k) / band.fall;
        all += w * sAll[hi + k];
        ves += w * sVes[hi + k];
        r += reached[hi + k];
      }
      if (all <= 0.0) continue;
      const double purity = ves / all, coverage = r / j.vessels;
      for (std::size_t k = 0; k < std::size(kTargets); ++k) {
        if (coverage >= kTargets[k] && purity > best2D[k].purity) {
          // Bin centres to magnitudes: bin k stands for (k + 0.5) * binWidth; the band starts hard.
          Trap g{(band.lo + 0.5f) * binWidth, (band.lo + 0.5f) * binWidth, (hi + 0.5f) * binWidth,
                 (hi + 0.5f + std::max(band.fall, 0)) * binWidth};
          if (band.lo == 0) g.a = g.b = -1.0f; // from 0 HU/mm
          best2D[k] = {t, g, true, purity, coverage};
        }
      }
    }
  }
}

// The primitive as the renderer's 2D table (4096 HU x kTableRows rows over [0, top]), opacity
// `height`, red; with `bone` a faint white bone ramp (900..2000 HU) in every row, for pictures.
shapetf::Classification table(const Primitive& p, float top, float height, bool bone) {
  const int rows = p.twoD ? kTableRows : 1;
  std::vector<shapetf::Rgb> c(static_cast<std::size_t>(kValueBins) * rows);
  std::vector<float> a(c.size(), 0.0f);
  for (int g = 0; g < rows; ++g) {
    const float m = (g + 0.5f) / kTableRows * top;
    for (int v = 0; v < kValueBins; ++v) {
      const float hu = static_cast<float>(v - 1024);
      const std::size_t i = static_cast<std::size_t>(g) * kValueBins + v;
      const float vessel = height * p.value(hu) * (p.twoD ? p.gradient(m) : 1.0f);
      const float boneAlpha = bone ? std::clamp((hu - 900.0f) / 1100.0f, 0.0f, 1.0f) * 0.05f : 0.0f;
      a[i] = std::max(vessel, boneAlpha);
      c[i] = vessel >= boneAlpha ? shapetf::Rgb{1.0f, 0.15f, 0.1f} : shapetf::Rgb{0.95f, 0.92f, 0.85f};
    }
  }
  if (!p.twoD) return shapetf::makeClassification(c, a, -1024.0f, 3072.0f);
  auto t2 = std::make_shared<shapetf::Classification2D>(
      shapetf::makeClassification2D(c, a, kValueBins, kTableRows, -1024.0f, 3072.0f, 0.0f, top));
  shapetf::Classification t = shapetf::valueEnvelope(*t2);
  t.gradientTable = std::move(t2);
  return t;
}

// Purity and coverage per voxel with the renderer's classification of `p`.
void exact(Primitive& p, const shapetf::HeadPhantomImage& img, const shapetf::Volume& g, float top) {
  const shapetf::Classification t = table(p, top, 1.0f, false);
  const shapetf::LutIndexMap map = shapetf::lutIndexMap(t, img.volume);
  double all = 0, ves = 0, reached = 0, vessels = 0;
  for (std::size_t i = 0; i < img.labels.size(); ++i) {
    const double x = map(img.volume.voxels[i]);
    const float o = p.twoD ? shapetf::classify2D(*t.gradientTable, x, g.valueScale * g.voxels[i]).a : shapetf::classify(t, x).a;
    const bool vessel = img.labels[i] == static_cast<std::uint8_t>(shapetf::HeadPhantomLabel::VESSEL) ||
                        img.labels[i] == static_cast<std::uint8_t>(shapetf::HeadPhantomLabel::ANEURYSM);
    all += o;
    if (vessel) {
      ves += o;
      vessels += 1;
      reached += o > 0.0f ? 1 : 0;
    }
  }
  p.purity = all > 0 ? ves / all : 0;
  p.coverage = vessels > 0 ? reached / vessels : 0;
}

void setLut(SoLut* lut, const shapetf::Classification& t) {
  const bool twoD = t.gradientTable != nullptr;
  const std::vector<float>& rgba = twoD ? t.gradientTable->rgba : t.rgba;
  const int n = static_cast<int>(rgba.size() / 4);
  lut->arrayColor.setNum(n);
  lut->arrayAlpha.setNum(n);
  SbColor* c = lut->arrayColor.startEditing();
  float* a = lut->arrayAlpha.startEditing();
  for (int i = 0; i < n; ++i) {
    c[i].setValue(rgba[4 * static_cast<std::size_t>(i)], rgba[4 * static_cast<std::size_t>(i) + 1], rgba[4 * static_cast<std::size_t>(i) + 2]);
    a[i] = rgba[4 * static_cast<std::size_t>(i) + 3];
  }
  lut->arrayColor.finishEditing();
  lut->arrayAlpha.finishEditing();
  lut->bitsUsed = 12;
  lut->gradientEntries = twoD ? t.gradientTable->gradientEntries : 1;
  if (twoD) lut->gradientRange.setValue(t.gradientTable->gradientMin, t.gradientTable->gradientMax);
}

void picture(const std::string& path, const shapetf::Volume& volume, const Primitive& p1, const Primitive& p2, float top) {
  constexpr int w = 384;
  shapetf::bench::VolumeSource source{std::make_shared<const shapetf::Volume>(volume)};
  auto* root = new SoSeparator;
  root->ref();
  root->addChild(ShapeTF::makeOrbitCamera(shapetf::volumeBox(volume), 180.0f, 60.0f, w, w));
  root->addChild(source.makeNode());
  auto* lut = new SoLut;
  root->addChild(lut);
  auto* slicer = new SoVolumeSlicer;
  slicer->classification = SoVolumeSlicer::POST;
  root->addChild(slicer);
  ShapeTF::OffscreenImageRenderer renderer(w, w);
  std::vector<std::uint8_t> both(static_cast<std::size_t>(2 * w) * w * 3);
  for (int side = 0; side < 2; ++side) {
    setLut(lut, table(side == 0 ? p1 : p2, top, 0.5f, true));
    const auto image = renderer.render(root);
    for (int y = 0; y < w; ++y)
      std::memcpy(&both[(static_cast<std::size_t>(y) * 2 * w + static_cast<std::size_t>(side) * w) * 3],
                  &image[static_cast<std::size_t>(y) * w * 3], static_cast<std::size_t>(w) * 3);
  }
  shapetf::writePng(path, 2 * w, w, 3, both, true);
  root->unref();
  std::printf("wrote %s (left 1D, right 2D, coverage target %.0f %%)\n", path.c_str(), 100 * kTargets[2]);
}

} // namespace

int main(int argc, char** argv) {
  int size = 128;
  std::string image;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) size = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--image") && i + 1 < argc) image = argv[++i];
    else {
      std::fprintf(stderr, "usage: bench_tf2d_purity [--size N] [--image PATH]\n");
      return 2;
    }
  }
  ShapeTF::init();
  SoDebugError::setHandlerCallback(shapetf::bench::quietCoinMessages, nullptr);
  shapetf::HeadPhantomOptions o;
  o.size = size;
  const shapetf::HeadPhantomImage img = shapetf::makeHeadPhantomImage(o);
  const shapetf::Volume g = shapetf::computeGradientMagnitude(img.volume);
  const float top = g.maxValue;
  const float binWidth = top / kGradientBins;
  Joint j;
  const std::size_t cells = static_cast<std::size_t>(kGradientBins) * kValueBins;
  j.all.assign(cells, 0.0);
  j.vessel.assign(cells, 0.0);
  for (std::size_t i = 0; i < img.labels.size(); ++i) {
    const int v = std::min<int>(img.volume.voxels[i], kValueBins - 1);
    const int b = std::min(kGradientBins - 1, static_cast<int>(g.valueScale * g.voxels[i] / binWidth));
    const std::size_t cell = static_cast<std::size_t>(b) * kValueBins + static_cast<std::size_t>(v);
    j.all[cell] += 1;
    if (img.labels[i] == static_cast<std::uint8_t>(shapetf::HeadPhantomLabel::VESSEL) ||
        img.labels[i] == static_cast<std::uint8_t>(shapetf::HeadPhantomLabel::ANEURYSM)) {
      j.vessel[cell] += 1;
      j.vessels += 1;
    }
  }
  j.prefixAll.assign(static_cast<std::size_t>(kGradientBins) * (kValueBins + 1), 0.0);
  j.prefixVessel = j.prefixAll;
  for (int b = 0; b < kGradientBins; ++b)
    for (int v = 0; v < kValueBins; ++v) {
      const std::size_t p = static_cast<std::size_t>(b) * (kValueBins + 1) + static_cast<std::size_t>(v);
      j.prefixAll[p + 1] = j.prefixAll[p] + j.all[static_cast<std::size_t>(b) * kValueBins + v];
      j.prefixVessel[p + 1] = j.prefixVessel[p] + j.vessel[static_cast<std::size_t>(b) * kValueBins + v];
    }
  std::vector<Primitive> best1D(std::size(kTargets)), best2D(std::size(kTargets));
  search(j, binWidth, best1D, best2D);
  std::printf("phantom %d^3 (CTA coverage), %.0f vessel/aneurysm voxels; largest gradient %.0f HU/mm\n", size, j.vessels, top);
  std::printf("target | 1D trapezoid (HU)            purity coverage | 2D: value (HU) x gradient (HU/mm)                 purity coverage | ratio\n");
  for (std::size_t k = 0; k < std::size(kTargets); ++k) {
    Primitive& a = best1D[k];
    Primitive& b = best2D[k];
    exact(a, img, g, top);
    exact(b, img, g, top);
    std::printf("%5.0f%% | %5.0f %5.0f %5.0f %5.0f  %14.3f %7.3f | %5.0f %5.0f %5.0f %5.0f x %4.0f %4.0f %4.0f %4.0f %7.3f %7.3f | %.2fx\n",
                100 * kTargets[k], a.value.a, a.value.b, a.value.c, a.value.d, a.purity, a.coverage, b.value.a, b.value.b, b.value.c,
                b.value.d, std::max(0.0f, b.gradient.a), std::max(0.0f, b.gradient.b), b.gradient.c, b.gradient.d, b.purity,
                b.coverage, a.purity > 0 ? b.purity / a.purity : 0.0);
  }
  if (!image.empty()) picture(image, img.volume, best1D[2], best2D[2], top);
  return 0;
}
