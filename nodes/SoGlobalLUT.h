#pragma once
/// \file
/// SoGlobalLUT: the global colourbar of a transfer function (thesis 4.2.2, SoRadGlobalLut).
///
/// A data node held in SoTFParams1D::globalLUT. Colour at normalized position p: see
/// shapetf::colorAt() (constant beyond the first and last position, linear between, black when
/// empty).
///
/// Fields:
///   - colors (SoMFColor): the colours. Default empty.
///   - positions (SoMFFloat): one normalized position in [0,1] per colour, ascending. Default empty.
///     With unequal counts the extra entries are ignored (and reported by the LUT engine and
///     `shapetf check`); unordered positions are sorted for the LUT, with a warning.
///
/// File format / defaults:
/// \code
/// SoGlobalLUT {
///   colors [ ]
///   positions [ ]
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ColorBar.h>

#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

/// The global colourbar of a transfer function (thesis 4.2.2); see the file description.
class SHAPETF_EXPORT SoGlobalLUT : public SoNode {
  SO_NODE_HEADER(SoGlobalLUT);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoGlobalLUT();

  /// The colours. Default empty.
  SoMFColor colors;
  /// One normalized position in [0,1] per colour, ascending. Default empty.
  SoMFFloat positions;

  /// The fields as a plain colourbar, exactly as stored (not repaired).
  shapetf::ColorBar toModel() const;
  /// Sets the fields from a plain colourbar, as stored.
  void setFromModel(const shapetf::ColorBar& bar);

protected:
  ~SoGlobalLUT() override;
};
