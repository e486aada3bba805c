#pragma once
/// \file
/// Sampling a TransferFunction into a lookup table: the one documented call every renderer,
/// engine and test uses.
///
/// Semantics, for N = entries:
///   - entry i stands for normalized position p = i / N (for the 12-bit CT defaults, entry i is the
///     data value -1024 + i HU); N must be in [1, 65536];
///   - alpha(i) = max over active trapezoids t of trapezoidAlpha(t', p), where t' is t repaired to
///     the nearest valid trapezoid (repairTrapezoid) if t breaks a restriction;
///   - colour(i) = the alpha-weighted mean, over active trapezoids with alpha > 0 at p, of each
///     trapezoid's colour at p (its own six anchors, or colorAt(globalColors, p) when
///     useGlobalColors);
///   - where no active trapezoid has alpha > 0 at p: alpha 0 and colorAt(globalColors, p), which is
///     black when the colourbar is empty.
/// Inactive trapezoids contribute nothing. The cost is O(N + covered entries): each trapezoid only
/// visits the entries inside [lowerLeft, lowerRight].

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/TransferFunction.h>

#include <vector>

namespace shapetf {

/// A sampled lookup table: one colour and one opacity per entry.
struct Lut {
  std::vector<Rgb> colors;  ///< colour of each entry
  std::vector<float> alpha; ///< opacity of each entry, in [0,1]
  /// Number of entries.
  int size() const { return static_cast<int>(alpha.size()); }
};

/// Largest supported table: 16-bit data.
constexpr int kMaxLutEntries = 1 << 16;

/// Fills `out` (resized to `entries`) as documented above. Throws shapetf::Error when entries is
/// outside [1, kMaxLutEntries]. Reuses out's storage, so repeated calls do not allocate.
SHAPETF_EXPORT void sampleLut(const TransferFunction& tf, int entries, Lut& out);

/// Convenience form of sampleLut() with 2^tf.bitsUsed entries.
SHAPETF_EXPORT Lut sampleLut(const TransferFunction& tf);

/// One trapezoid's own samples, the terms sampleLut() adds for it: for entry i in [begin, end)
/// (exactly the entries whose p = i / N it covers), alpha[i - begin] is its opacity at p and
/// r, g, b[i - begin] its colour there (own anchors, or the colourbar table when
/// useGlobalColors). sampleLut() adds alpha * colour and alpha per entry, so a sampler built on
/// these samples (the 2D LUT, core/LutSampler2D.h) reproduces its values bit for bit.
struct TrapezoidSamples {
  int begin = 0;            ///< First covered entry.
  int end = 0;              ///< One past the last covered entry.
  std::vector<float> alpha; ///< Opacity per covered entry, index i - begin.
  std::vector<float> r;     ///< Red per covered entry, index i - begin.
  std::vector<float> g;     ///< Green per covered entry, index i - begin.
  std::vector<float> b;     ///< Blue per covered entry, index i - begin.
};

/// Fills `out` for trapezoid `t` (used as given: repair it first) and a table of `entries`
/// entries; `globalTable` (entries colours, see colorBarTable()) serves useGlobalColors. Throws
/// shapetf::Error when entries is outside [1, kMaxLutEntries].
SHAPETF_EXPORT void sampleTrapezoid(const Trapezoid& t, int entries, const std::vector<Rgb>& globalTable,
                                    TrapezoidSamples& out);

/// The colourbar at every entry i (p = i / N), as sampleLut() uses it: black when it is empty.
SHAPETF_EXPORT std::vector<Rgb> colorBarTable(const ColorBar& bar, int entries);

} // namespace shapetf
