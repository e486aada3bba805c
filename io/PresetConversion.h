#pragma once
/// \file
/// Presets (io/VolumePropertyPreset.h) to the trapezoid model and back.
///
/// importPreset():
///   - data range: from the leftmost to the rightmost point of the opacity and colour transfers
///     together (Slicer's CT presets span -3024 .. 3071 HU), or the options' range; bitsUsed from
///     the options (12);
///   - opacity: fitOpacity() (core/OpacityFit.h) of the normalized opacity points;
///   - colours: the colour points become the global colourbar (exact: both are linear between the
///     same points). Each primitive then either takes its six colours from the colour transfer at
///     its anchors (per-primitive colours, which travel with the primitive when it is edited) when
///     that reproduces the colour transfer within colorTolerance on every LUT entry with alpha > 0,
///     or uses the colourbar (useGlobalColors) otherwise;
///   - the report measures the sampled LUT (sampleLut, 2^bitsUsed entries) against the preset:
///     largest and mean |alpha - preset opacity| over all entries, largest colour channel error
///     over the entries with alpha > 0.
///
/// exportPreset(): opacity points are opacityBreakpoints() (exact), colour points colorPolyline()
/// of the LUT (2^bitsUsed entries) within colorTolerance, both mapped to data units.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/OpacityFit.h>
#include <ShapeTF/core/TransferFunction.h>
#include <ShapeTF/io/VolumePropertyPreset.h>

#include <cmath>
#include <string>

namespace shapetf {

struct PresetImportOptions {
  OpacityFitOptions fit;
  int bitsUsed = 12;
  /// When both are finite (and min < max): the data range to import onto instead of the preset's
  /// own; the preset is cut to it or extended by its end values (VTK's clamping), so that presets
  /// of different ranges share one parameter space (for a PCA over them).
  double rangeMin = std::nan("");
  double rangeMax = std::nan("");
  /// Largest colour channel error accepted for per-primitive colours (half an 8-bit step, so that
  /// an export and import again stays within one step).
  double colorTolerance = 0.5 / 255.0;
};

struct PresetImportReport {
  std::string name;
  int primitives = 0;
  /// OpacityFitResult::lowerBound: no cover of the fit's candidates has fewer primitives.
  int lowerBound = 0;
  bool exact = false;
  bool withinTolerance = false;
  bool perPrimitiveColors = false;
  double maxOpacityError = 0.0;
  double meanOpacityError = 0.0;
  double maxColorError = 0.0;
};

struct PresetImport {
  TransferFunction tf;
  PresetImportReport report;
};

/// Throws shapetf::Error (naming the preset) when all points share one position (no data range).
SHAPETF_EXPORT PresetImport importPreset(const VolumePropertyPreset& preset, const PresetImportOptions& options = {});

/// The preset of `tf`; its gradient opacity is left empty (writers supply full opacity).
SHAPETF_EXPORT VolumePropertyPreset exportPreset(const TransferFunction& tf, const std::string& name,
                                                 const PresetShading& shading,
                                                 double colorTolerance = 0.5 / 255.0);

/// The preset's opacity at data value x (clamped ends, later point at a shared position).
SHAPETF_EXPORT double presetOpacityAt(const VolumePropertyPreset& preset, double x);
/// The preset's colour at data value x, linear in RGB.
SHAPETF_EXPORT Rgb presetColorAt(const VolumePropertyPreset& preset, double x);

} // namespace shapetf
