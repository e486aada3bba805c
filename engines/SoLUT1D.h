#pragma once
/// \file
/// SoLUT1D: the engine that turns a parametric description into the colour and alpha arrays of a
/// lookup table (thesis 4.1.2, SoRadLUT1D; connected to SoLut as in thesis Figure 4.4).
///
/// Inputs:
///   - params (SoSFNode): the SoTFParams1D to sample. Default NULL.
///   - bitsUsed (SoSFInt32): the table has N = 2^bitsUsed entries; in [1, 16], values outside are
///     clamped with a warning naming the value. Default 12.
/// Outputs:
///   - arrayColor (SoMFColor): N colours.
///   - arrayAlpha (SoMFFloat): N opacities in [0,1].
///
/// Entry i stands for normalized position p = i / N; the values are exactly those of
/// shapetf::sampleLut() (see core/LutSampler.h): alpha the maximum over active trapezoids, colour
/// the alpha-weighted mean of the covering trapezoids' colours, the global colourbar's colour
/// (black without one) where nothing covers p. With no description, or a node that is not an
/// SoTFParams1D, the outputs are N black entries with alpha 0 (the latter with a warning).
/// An invalid trapezoid is repaired for the table and named in one warning until it changes.
///
/// The engine re-evaluates lazily after any change of the description, of one of its trapezoids
/// or its colourbar (ordinary Coin notification through the SoSFNode/SoMFNode fields).
///
/// File format / defaults:
/// \code
/// SoLUT1D {
///   params NULL
///   bitsUsed 12
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/LutSampler.h>

#include <Inventor/engines/SoEngine.h>
#include <Inventor/engines/SoSubEngine.h>
#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>

#include <string>

/// Samples an SoTFParams1D into colour and opacity arrays (thesis Figure 4.4); see the file description.
class SHAPETF_EXPORT SoLUT1D : public SoEngine {
  SO_ENGINE_HEADER(SoLUT1D);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoLUT1D();

  /// The SoTFParams1D to sample. Default NULL.
  SoSFNode params;
  /// Bits of the table: 2^bitsUsed entries, in [1, 16]. Default 12.
  SoSFInt32 bitsUsed;

  /// Output (SoMFColor): the entry colours.
  SoEngineOutput arrayColor; // (SoMFColor)
  /// Output (SoMFFloat): the entry opacities in [0,1].
  SoEngineOutput arrayAlpha; // (SoMFFloat)

  /// The table of the last evaluation (evaluates first if an input changed).
  const shapetf::Lut& getLut();

protected:
  ~SoLUT1D() override;

private:
  void evaluate() override;
  void inputChanged(SoField* which) override;
  void computeLut();
  void warnOnce(const std::string& key, const std::string& message);

  shapetf::Lut lut_;
  bool lutStale_ = true;
  std::string lastWarnings_;
  std::string currentWarnings_;
};
