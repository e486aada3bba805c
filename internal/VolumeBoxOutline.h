#pragma once
// The GL side of SoTFVolumeShape's draw styles LINES and POINTS (and SoComplexity BOUNDING_BOX):
// the volume's box as its 12 edges or 8 corners in the current colour, line width and point size.

#include <array>

namespace shapetf::internal {

/// Corner c of the box has bit 0 = +x side, bit 1 = +y, bit 2 = +z (shapetf::Box::corner order),
/// already in the node's object space (patient orientation applied).
using BoxCorners = std::array<std::array<float, 3>, 8>;

/// Draws the 12 edges (points == false) or the 8 corners (points == true) with immediate-mode GL.
void drawBoxOutline(const BoxCorners& corners, bool points);

} // namespace shapetf::internal
