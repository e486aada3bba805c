#pragma once
/// \file
/// The global colourbar (thesis 4.2.2): colours at ascending normalized positions, linear between.
///
/// colorAt(p): with no entries, black; with one, that colour everywhere; left of the first position
/// the first colour, right of the last the last colour (no extrapolation); between two positions
/// linear interpolation; at equal positions a step (p at the shared position takes the later colour).
/// Positions must ascend in [0,1] and there must be as many colours as positions; checkColorBar()
/// lists what breaks that, repairColorBar() sorts, clamps and truncates to the shorter list.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Rgb.h>

#include <string>
#include <vector>

namespace shapetf {

/// Colours at normalized positions; see the file description.
struct ColorBar {
  std::vector<float> positions; ///< ascending, in [0,1]
  std::vector<Rgb> colors;      ///< one per position

  /// True when the bar has no usable entry (no positions or no colours).
  bool empty() const { return positions.empty() || colors.empty(); }
  /// Equal positions and colours (exact comparison).
  friend bool operator==(const ColorBar& a, const ColorBar& b) {
    return a.positions == b.positions && a.colors == b.colors;
  }
};

/// The colour of `bar` at normalized position `p` (see above).
SHAPETF_EXPORT Rgb colorAt(const ColorBar& bar, float p);

/// Each problem as a sentence: count mismatch, a position outside [0,1] or not finite, positions
/// out of order. Empty when the bar is well formed.
SHAPETF_EXPORT std::vector<std::string> checkColorBar(const ColorBar& bar);

/// Drops unpaired entries and non-finite positions, clamps positions to [0,1], sorts by position
/// (stable, so equal positions keep their order).
SHAPETF_EXPORT ColorBar repairColorBar(const ColorBar& bar);

} // namespace shapetf
