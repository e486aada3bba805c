#pragma once
/// \file
/// SoLUT2D: the engine that samples an SoTFParams2D into the colour and alpha arrays of a 2D
/// lookup table over value x gradient magnitude (issue 16), after SoLUT1D.
///
/// Inputs:
///   - params (SoSFNode): the SoTFParams2D to sample. Default NULL.
///   - bitsUsed (SoSFInt32): the table has N = 2^bitsUsed value entries; in [1, 16], values outside
///     are clamped with a warning naming the value. Default 12 (connect it to
///     SoTFParams2D.bitsUsed).
///   - gradientEntries (SoSFInt32): M, the number of gradient entries (rows), in [1, 4096]; values
///     outside are clamped with a warning naming the value, and M is lowered (with a warning) where
///     N * M would exceed 2^24 entries. Default 256 (shapetf::kDefaultGradientEntries): at 4096
///     value entries a 4 M-entry table, 64 MiB as RGBA floats, and finer than the gradient
///     structure of CT (1000 HU/mm over 256 rows is about 4 HU/mm a row).
/// Outputs:
///   - arrayColor (SoMFColor): N * M colours.
///   - arrayAlpha (SoMFFloat): N * M opacities in [0,1].
///
/// Layout: entry (v, g) is at index g * N + v (value fastest, one row per gradient entry). Value
/// entry v stands for p = v / N (as in 1D); gradient entry g for the middle of its bin,
/// q = (g + 0.5) / M, i.e. gradientRange[0] + (g + 0.5) / M * (gradientRange[1] - gradientRange[0])
/// HU/mm. The values are exactly those of shapetf::sampleLut2D() (core/LutSampler2D.h, which says
/// why): alpha the maximum over active primitives, colour the alpha-weighted mean of the covering
/// primitives' colours, the colourbar's colour (black without one) where nothing covers.
/// With no description, or a node that is not an SoTFParams2D, the outputs are N * M black
/// entries with alpha 0 (the latter with a warning). An invalid primitive is repaired on each axis
/// for the table and named in one warning until it changes.
///
/// A renderer needs N, M and the gradient range beside the arrays: connect SoLut.gradientEntries
/// to this engine's gradientEntries and SoLut.gradientRange to SoTFParams2D.gradientRange.
///
/// The engine re-evaluates lazily after any change of the description, one of its primitives or
/// its colourbar.
///
/// File format / defaults:
/// \code
/// SoLUT2D {
///   params NULL
///   bitsUsed 12
///   gradientEntries 256
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/LutSampler2D.h>

#include <Inventor/engines/SoEngine.h>
#include <Inventor/engines/SoSubEngine.h>
#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>

#include <string>

/// Samples an SoTFParams2D into N x M colour and opacity arrays; see the file description.
class SHAPETF_EXPORT SoLUT2D : public SoEngine {
  SO_ENGINE_HEADER(SoLUT2D);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoLUT2D();

  /// The SoTFParams2D to sample. Default NULL.
  SoSFNode params;
  /// Bits of the value axis: 2^bitsUsed value entries, in [1, 16]. Default 12.
  SoSFInt32 bitsUsed;
  /// Gradient entries (rows) M, in [1, 4096]. Default 256.
  SoSFInt32 gradientEntries;

  /// Output (SoMFColor): N * M colours, index g * N + v.
  SoEngineOutput arrayColor; // (SoMFColor)
  /// Output (SoMFFloat): N * M opacities in [0,1], index g * N + v.
  SoEngineOutput arrayAlpha; // (SoMFFloat)

  /// The table of the last evaluation (evaluates first if an input changed).
  const shapetf::Lut2D& getLut();

protected:
  ~SoLUT2D() override;

private:
  void evaluate() override;
  void inputChanged(SoField* which) override;
  void computeLut();
  void warnOnce(const std::string& key, const std::string& message);

  shapetf::Lut2D lut_;
  bool lutStale_ = true;
  std::string lastWarnings_;
  std::string currentWarnings_;
};
