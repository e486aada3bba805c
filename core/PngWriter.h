#pragma once
/// \file
/// A small PNG encoder (8-bit RGB or RGBA, zlib-compressed, no filtering) for rendered images;
/// writePng() goes through writeFileAtomically, so a failed write never leaves a partial file.

#include <ShapeTF/ShapeTFExport.h>

#include <cstdint>
#include <string>
#include <vector>

namespace shapetf {

/// PNG file contents of a width x height image with `channels` (3 = RGB, 4 = RGBA) bytes per
/// pixel. `bottomUp`: rows are stored bottom row first (OpenGL / SoOffscreenRenderer order).
/// Throws shapetf::Error for sizes below 1, channels other than 3 or 4, or a pixel buffer of the
/// wrong length.
SHAPETF_EXPORT std::string encodePng(int width, int height, int channels, const std::vector<std::uint8_t>& pixels,
                                     bool bottomUp);

/// encodePng() written atomically to `path`. Throws shapetf::Error naming the file on failure.
SHAPETF_EXPORT void writePng(const std::string& path, int width, int height, int channels,
                             const std::vector<std::uint8_t>& pixels, bool bottomUp);

} // namespace shapetf
