#pragma once
/// \file
/// Post-classification with a 2D lookup table over value x gradient magnitude (2D transfer
/// functions; thesis 8.3). The GL shader of SoVolumeSlicer and the CPU reference compositor both
/// follow exactly this definition.
///
/// The table has N value entries times M gradient entries, entry (v, g) at index g * N + v (value
/// fastest), the layout of the arrays of a 2D LUT engine (SoLUT2D) and of SoLut with
/// gradientEntries M. The value axis is that of the 1D table (core/Classification.h): value entry v
/// stands for dataMin + v / N * (dataMax - dataMin), position x as there, linear between entries
/// floor(x) and floor(x) + 1, clamped to the first and last entry. The gradient axis is binned:
/// gradient entry g stands for the magnitude gradientMin + (g + 0.5) / M * (gradientMax -
/// gradientMin) (HU/mm for CT), so a magnitude m has the position
/// y = (m - gradientMin) / (gradientMax - gradientMin) * M - 0.5, linear between rows floor(y) and
/// floor(y) + 1, clamped to row 0 below and row M - 1 above. Colour and opacity are bilinear in
/// (x, y); opacity correction is that of the 1D table.
///
/// A renderer that cannot use the 2D table (pre-integration, 2D textures) classifies with its
/// value envelope (valueEnvelope()): per value entry the largest opacity over the gradient rows and
/// the opacity-weighted mean colour (the plain mean where every row is transparent). It never
/// hides what some gradient shows (empty-space skipping uses it) and equals the 1D table whose
/// rows the 2D table repeats.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>

#include <vector>

namespace shapetf {

/// A 2D (value x gradient magnitude) classification table as the renderers use it.
struct Classification2D {
  /// 4 floats per entry (r, g, b, alpha in [0,1]), entry (v, g) at g * valueEntries + v.
  std::vector<float> rgba;
  int valueEntries = 0;    ///< N, entries along the value axis.
  int gradientEntries = 0; ///< M, entries along the gradient axis.
  /// Data values (HU for CT) of value entry 0 and of the end of the last entry.
  float dataMin = -1024.0f;
  float dataMax = 3072.0f; ///< See dataMin.
  /// Magnitudes the gradient axis spans (data units per mm), finite with min < max.
  float gradientMin = 0.0f;
  float gradientMax = 1000.0f; ///< See gradientMin.

  /// True when the table holds no entries (the renderer then uses no 2D table).
  bool empty() const { return rgba.empty(); }
};

/// The table from colour and alpha arrays of valueEntries * gradientEntries entries in the layout
/// above, components clamped to [0,1], NaN alpha taken as 0 (as makeClassification()). Arrays of
/// other lengths give an empty table (the caller warns).
SHAPETF_EXPORT Classification2D makeClassification2D(const std::vector<Rgb>& colors, const std::vector<float>& alpha,
                                                     int valueEntries, int gradientEntries, float dataMin, float dataMax,
                                                     float gradientMin, float gradientMax);

/// The continuous gradient position y of magnitude m (see above, before clamping).
SHAPETF_EXPORT double gradientPosition(const Classification2D& table, double magnitude);

/// Colour and opacity at value position x (as core/Classification.h's classify()) and gradient
/// magnitude m, as defined above. An empty table gives transparent black.
SHAPETF_EXPORT Rgba classify2D(const Classification2D& table, double x, double magnitude);

/// The 1D table of the value envelope (see above), with the 2D table's data range.
SHAPETF_EXPORT Classification valueEnvelope(const Classification2D& table);

} // namespace shapetf
