#pragma once
/// \file
/// Sampling a TransferFunction2D into a 2D lookup table (value x gradient magnitude): the one
/// documented call the 2D LUT engine (SoLUT2D), renderers and tests use.
///
/// Table: N value entries times M gradient entries, RGBA, stored row after row with the value
/// index fastest: entry (v, g) is at index g * N + v.
///   - N is 2^bitsUsed (in [1, 65536]), as in 1D; value entry v stands for p = v / N, exactly the
///     1D convention (core/LutSampler.h), so that for 12-bit CT entry v is the data value
///     -1024 + v HU and a row with no gradient restriction is the 1D table bit for bit.
///   - M is a parameter in [1, kMaxGradientEntries], default kDefaultGradientEntries = 256.
///     Gradient entry g stands for the middle of its bin: q = (g + 0.5) / M, i.e. the gradient
///     magnitude gradientMin + (g + 0.5) / M * (gradientMax - gradientMin) HU/mm. Why the middle
///     and not g / M as on the value axis: data values are integers and entry v is one of them
///     exactly, but gradient magnitudes are continuous, so bin g stands for all of
///     [g / M, (g + 1) / M) and its middle is its fair representative; it is also where a GL
///     texture of M texels has texel g's centre, so a renderer that looks up texture coordinate
///     q = (|grad| - gradientMin) / (gradientMax - gradientMin) reads entry g unblended at q_g.
///     No entry sits at q = 0 or q = 1, so a band edge exactly at the range's end decides
///     nothing by itself.
///   - alpha(v, g) = max over active primitives t of alpha_1D(t', p) * s(t', q), where t' is t
///     repaired on each axis (repairTrapezoid2D) if it breaks a restriction, alpha_1D is the
///     value-axis opacity exactly as sampleLut() computes it and s the gradient shape
///     (gradientShape(), core/Trapezoid2D.h);
///   - colour(v, g) = the alpha-weighted mean, over active primitives with alpha > 0 there, of each
///     primitive's colour at p (its own six anchors, or the colourbar when useGlobalColors);
///     where no active primitive has alpha > 0: alpha 0 and the colourbar's colour at p (black
///     without one). The same combination rule as 1D.
/// Cost: O(N * M + M * covered entries). Rows whose gradient shapes equal the previous row's are
/// copied (all rows, when no primitive restricts the gradient).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/TransferFunction2D.h>

#include <vector>

namespace shapetf {

/// Default number of gradient entries M.
constexpr int kDefaultGradientEntries = 256;
/// Largest M.
constexpr int kMaxGradientEntries = 4096;
/// Largest table, N * M entries (16.7 M: 16-bit data needs M <= 256).
constexpr int kMaxLut2DEntries = 1 << 24;

/// A sampled 2D LUT: N x M colours and opacities, value fastest.
struct Lut2D {
  int valueEntries = 0;    ///< N
  int gradientEntries = 0; ///< M
  std::vector<Rgb> colors; ///< N * M, index g * N + v
  std::vector<float> alpha; ///< N * M, index g * N + v
  /// Entry of value entry v and gradient entry g: g * N + v.
  int index(int v, int g) const { return g * valueEntries + v; }
  /// N * M, the number of entries.
  int size() const { return static_cast<int>(alpha.size()); }
};

/// Normalized gradient position of gradient entry g of M: (g + 0.5) / M.
inline float gradientBinPosition(int g, int gradientEntries) {
  return (static_cast<float>(g) + 0.5f) / static_cast<float>(gradientEntries);
}

/// Fills `out` (N * M entries) as documented above. Throws shapetf::Error naming the value when
/// valueEntries is outside [1, 65536], gradientEntries outside [1, kMaxGradientEntries] or their
/// product above kMaxLut2DEntries. Reuses out's storage.
SHAPETF_EXPORT void sampleLut2D(const TransferFunction2D& tf, int valueEntries, int gradientEntries, Lut2D& out);

/// Convenience form: 2^tf.bitsUsed value entries (bitsUsed in [1, 16], else shapetf::Error).
SHAPETF_EXPORT Lut2D sampleLut2D(const TransferFunction2D& tf, int gradientEntries = kDefaultGradientEntries);

} // namespace shapetf
