#pragma once
/// \file
/// Moving a colour position of the global colourbar with its triangle dragger (thesis 4.2.2).
///
/// A position moves only horizontally and must stay in [0,1] and between its neighbours (equal
/// neighbours are allowed: a step); a move that would break that keeps the last valid position,
/// like the trapezoid restrictions.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/ColorBar.h>

namespace shapetf {

/// One motion event of a drag of position `index` that began at `startPosition` and has moved
/// `dx` in total: sets bar.positions[index] and returns true when the result keeps the order and
/// [0,1]; otherwise leaves `bar` unchanged and returns false (also for an index out of range).
SHAPETF_EXPORT bool dragColorPosition(ColorBar& bar, int index, float startPosition, float dx);

} // namespace shapetf
