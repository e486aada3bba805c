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

/// How importPreset() fits a preset.
struct PresetImportOptions {
  /// The opacity fit's tolerance and primitive limit (core/OpacityFit.h); its `entries` is
  /// replaced by 2^bitsUsed. Default: tolerance 1/255, at most 128 primitives.
  OpacityFitOptions fit;
  /// Bits of the imported TF, in [1, 16] (else importPreset() throws); the LUT the fit and the
  /// report are measured on has 2^bitsUsed entries. Default 12.
  int bitsUsed = 12;
  /// When both are finite (and min < max): the data range to import onto instead of the preset's
  /// own; the preset is cut to it or extended by its end values (VTK's clamping), so that presets
  /// of different ranges share one parameter space (for a PCA over them). Data units. Default NaN
  /// (the preset's own range).
  double rangeMin = std::nan("");
  double rangeMax = std::nan(""); ///< See rangeMin.
  /// Largest colour channel error accepted for per-primitive colours (half an 8-bit step, so that
  /// an export and import again stays within one step).
  double colorTolerance = 0.5 / 255.0;
};

/// How well an imported TF reproduces its preset, measured on the sampled LUT.
struct PresetImportReport {
  /// The preset's name.
  std::string name;
  /// Trapezoids and ramps of the imported TF.
  int primitives = 0;
  /// OpacityFitResult::lowerBound: no cover of the fit's candidates has fewer primitives.
  int lowerBound = 0;
  /// The fit found the opacity exactly and the sampled LUT agrees within 1e-4 on every entry.
  bool exact = false;
  /// The fit kept its tolerance and the sampled LUT is within fit.tolerance of the preset's
  /// opacity on every entry.
  bool withinTolerance = false;
  /// Each primitive carries its own six colours (true) or uses the global colourbar (false).
  bool perPrimitiveColors = false;
  /// Largest |LUT alpha - preset opacity| over all LUT entries (entry i at data value dataMin +
  /// i / N (dataMax - dataMin), N = 2^bitsUsed).
  double maxOpacityError = 0.0;
  /// Mean of the same over all entries.
  double meanOpacityError = 0.0;
  /// Largest |LUT colour channel - preset colour channel| over the entries with alpha > 0.
  double maxColorError = 0.0;
};

/// The result of importPreset().
struct PresetImport {
  TransferFunction tf;       ///< The imported TF (data range, bitsUsed, primitives, colourbar).
  PresetImportReport report; ///< How well it reproduces the preset.
};

/// Imports `preset` as described above. Throws shapetf::Error (the message starts with
/// "import, preset \"NAME\"" for the checks of io/PresetValidation.h, "preset \"NAME\"" for the
/// others) when the preset fails validatePreset(), options.bitsUsed is outside [1, 16], all points
/// share one position (no data range) or the options' range is empty, the range does not fit a
/// float interval (beyond 1e30 or narrower than float resolution), or the opacity fit refuses the
/// points (more than kMaxFitPoints - 2 opacity points strictly inside the range, or fit options
/// out of range).
SHAPETF_EXPORT PresetImport importPreset(const VolumePropertyPreset& preset, const PresetImportOptions& options = {});

/// The preset of `tf`; its gradient opacity is left empty (writers supply full opacity),
/// interpolation 1 and colorSpace "RGB". Positions are in data units. The LUT has 2^bitsUsed
/// entries with bitsUsed clamped to [1, 16]. Throws shapetf::Error ("TF \"NAME\": data range ...
/// is not an interval") when dataMin/dataMax are not finite with dataMin < dataMax, and for a
/// colorTolerance that is not a finite number >= 0 (colorPolyline()).
SHAPETF_EXPORT VolumePropertyPreset exportPreset(const TransferFunction& tf, const std::string& name,
                                                 const PresetShading& shading,
                                                 double colorTolerance = 0.5 / 255.0);

/// The preset's opacity at data value x (clamped ends, later point at a shared position; 0 when
/// there are no points). Positions are assumed non-decreasing (not checked here).
SHAPETF_EXPORT double presetOpacityAt(const VolumePropertyPreset& preset, double x);
/// The preset's colour at data value x, linear in RGB with the same rules (black when there are no
/// colour points).
SHAPETF_EXPORT Rgb presetColorAt(const VolumePropertyPreset& preset, double x);

} // namespace shapetf
