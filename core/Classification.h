#pragma once
/// \file
/// Post-classification: how a renderer maps a (trilinearly interpolated) stored voxel value to
/// colour and opacity through a lookup table. The GL shader and the CPU reference compositor both
/// follow exactly this definition.
///
/// For a table of N entries that spans the data range [dataMin, dataMax] (entry i stands for the
/// data value dataMin + i / N * (dataMax - dataMin), as in core/LutSampler.h), a stored value s of
/// a volume (data value valueOffset + valueScale * s, see core/Volume.h) has the continuous table
/// position x = (valueOffset + valueScale * s - dataMin) / (dataMax - dataMin) * N. Its colour and
/// opacity are linear between entries floor(x) and floor(x) + 1, clamped to entry 0 below and to
/// entry N - 1 above (so data outside the range takes the first or last entry).
///
/// Opacity correction: a table opacity is that of a layer `referenceDistance` thick (one voxel,
/// the smallest spacing); a sample that stands for a layer of thickness t gets
/// 1 - (1 - alpha)^(t / referenceDistance).

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/Volume.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace shapetf {

struct Classification2D;

/// A renderer's lookup table: RGBA entries (colour not premultiplied) and the data range they span.
struct Classification {
  /// 4 floats per entry: r, g, b, alpha, all in [0,1].
  std::vector<float> rgba;
  float dataMin = -1024.0f; ///< data value of entry 0 (e.g. HU)
  float dataMax = 3072.0f;  ///< data value one past the last entry (entry N)
  /// A 2D table over value x gradient magnitude (core/Classification2D.h), NULL for a 1D TF; then
  /// rgba holds its value envelope, which renderers that cannot classify in 2D use.
  std::shared_ptr<const Classification2D> gradientTable;

  /// Entries N.
  int size() const { return static_cast<int>(rgba.size() / 4); }
  /// True without entries (renderers then draw nothing).
  bool empty() const { return rgba.empty(); }
};

/// x = scale * s + offset, the table position of stored value s.
struct LutIndexMap {
  double scale = 1.0;  ///< table entries per stored-value unit
  double offset = 0.0; ///< table position of stored value 0
  /// The table position of stored value s.
  double operator()(double s) const { return scale * s + offset; }
};

/// A colour with opacity; premultiplied or not as each function says.
struct Rgba {
  float r = 0.0f; ///< red
  float g = 0.0f; ///< green
  float b = 0.0f; ///< blue
  float a = 0.0f; ///< opacity (or, for PreIntegratedTable::meanExtinction, mean extinction)
};

/// The table from a sampled Lut (see sampleLut) and its data range. Colour and alpha arrays of
/// unequal length are cut to the shorter one (the caller warns).
SHAPETF_EXPORT Classification makeClassification(const std::vector<Rgb>& colors, const std::vector<float>& alpha,
                                                 float dataMin, float dataMax);

/// The mapping of a volume's stored values into the table. An empty table or a degenerate data
/// range (dataMax <= dataMin or not finite) maps everything to position 0.
SHAPETF_EXPORT LutIndexMap lutIndexMap(const Classification& table, const Volume& volume);

/// Colour and opacity at table position x, as defined above. An empty table gives transparent black.
SHAPETF_EXPORT Rgba classify(const Classification& table, double x);

/// 1 - (1 - alpha)^ratio, ratio = sample thickness / reference thickness.
SHAPETF_EXPORT float correctOpacity(float alpha, float ratio);

/// Answers "does any table entry in [first, last] have alpha > 0?" in O(1) after an O(N) build, so
/// that empty-space skipping can be updated on every TF change without touching the voxels.
class SHAPETF_EXPORT OpacityRangeQuery {
public:
  /// Builds the prefix counts of `table`'s entries with alpha > 0, O(N).
  explicit OpacityRangeQuery(const Classification& table);
  /// Entries first..last inclusive, clamped to the table (empty range: false).
  bool anyOpaque(int first, int last) const;
  /// The same for the stored values smin..smax of a volume through `map`, including the entries
  /// that linear interpolation between them touches: anyOpaque(firstEntryAt(x0),
  /// lastEntryAt(x1)) for the two values' positions x0 <= x1.
  bool anyOpaqueForValues(const LutIndexMap& map, double smin, double smax) const;

  /// The lowest entry that classify()'s interpolation reads at table position x or above it:
  /// floor(x) clamped to [0, N - 1]; 0 for NaN. 0 for an empty table.
  int firstEntryAt(double x) const;
  /// The highest entry it reads at x or below it: floor(x) + 1 clamped to [0, N - 1]; N - 1 for
  /// NaN (so a NaN position never hides an entry). 0 for an empty table.
  int lastEntryAt(double x) const;
  /// The first entry >= `first` (clamped to [0, N - 1]) with alpha > 0; N when there is none.
  /// So anyOpaque(first, last) == (nextOpaque(first) <= last) for first, last in [0, N - 1].
  int nextOpaque(int first) const;

private:
  std::vector<int> prefix_; // prefix_[i] = entries with alpha > 0 among 0..i-1
  std::vector<int> next_;   // next_[i] = nextOpaque(i)
};

} // namespace shapetf
