#pragma once
// The head phantom's image buffer and its point spread function (core/HeadPhantom.cpp), apart
// from the anatomy. Internal.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace shapetf::internal {

// Until the final rounding the image is kept in the output's own 16 bits as fixed point, 1/16 HU
// over -1024..3071 HU: one buffer instead of a float copy (the cost of a big phantom is mostly
// touching memory), at most 1/32 HU off per step.
using Fixed = std::uint16_t;
inline Fixed toFixed(float hu) { return static_cast<Fixed>(std::clamp(std::lround((hu + 1024.0f) * 16.0f), 0l, 65535l)); }
inline float fromFixed(Fixed f) { return static_cast<float>(f) / 16.0f - 1024.0f; }

// Separable Gaussian blur of full width at half maximum `fwhmVoxels` (> 0), in place, of the box
// lo..hi (inclusive) of a size^3 field, edges replicated. Outside the box the field is air, which
// the blur leaves as it is: the box is the tissue's extent, widened here by the kernel radius.
void blurPhantom(std::vector<Fixed>& field, int size, float fwhmVoxels, std::array<int, 3> lo, std::array<int, 3> hi);

} // namespace shapetf::internal
