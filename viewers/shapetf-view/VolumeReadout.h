#pragma once
// What the status bar shows under the mouse: the volume's value (HU), voxel index and patient
// position at the first visible sample (SoTFVolumeShape's pick). Plain Coin, no Qt.

#include <Inventor/SbVec2s.h>
#include <Inventor/SbViewportRegion.h>

#include <string>

class SoNode;

namespace shapetf::view {

/// Picks the scene `root` at `pixel` (from the bottom-left of `viewport`) with an SoRayPickAction
/// and returns the readout of the first SoTFVolumeDetail hit, e.g.
/// "312 HU  voxel (61, 40, 77)  R 12.3  A 40.1  I 25.0 mm" (patient
/// LPS coordinates as their letters: x < 0 right, else left; y < 0 anterior, else posterior;
/// z < 0 inferior, else superior), or "" when the ray hits no volume
/// (or hits other geometry first). With an SoTFViewportGroup in the scene only the child whose
/// region holds the pixel is picked, in its own region.
std::string volumeReadoutAt(SoNode* root, const SbViewportRegion& viewport, const SbVec2s& pixel);

} // namespace shapetf::view
