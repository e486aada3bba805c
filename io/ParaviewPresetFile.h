#pragma once
/// \file
/// ParaView's colour-map presets (the JSON of "Save as preset" / "Import"), read and written.
///
/// A file is a JSON array of preset objects (a single object is accepted too). Each has "Name"
/// (string), "RGBPoints" ([x, r, g, b, ...], a multiple of 4 numbers), "Points" (the opacity,
/// [x, alpha, midpoint, sharpness, ...], a multiple of 4) and "ColorSpace" ("RGB" when absent).
/// Reading needs Name, RGBPoints and Points; a midpoint other than 0.5 or a sharpness other than 0
/// (a curved segment in VTK) and a ColorSpace other than RGB are read as linear RGB segments with
/// a warning in VolumePropertyPreset::warnings. Other members are ignored. Errors (malformed JSON,
/// a missing member, a count that is not a multiple of 4, a value that is not a number, and
/// everything validatePreset() checks) throw shapetf::Error naming the file, preset and value.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/io/VolumePropertyPreset.h>

#include <string>
#include <vector>

namespace shapetf {

/// Reads the presets of the ParaView JSON file `path` (see above); throws shapetf::Error.
SHAPETF_EXPORT std::vector<VolumePropertyPreset> readParaviewPresets(const std::string& path);
/// As readParaviewPresets() for JSON `text`; `fileName` names it in messages.
SHAPETF_EXPORT std::vector<VolumePropertyPreset> parseParaviewPresets(const std::string& text,
                                                                       const std::string& fileName);

/// An array of one object per preset, midpoints 0.5 and sharpness 0 (linear segments). Bytes of a
/// name that are not valid UTF-8 are written as U+FFFD.
SHAPETF_EXPORT std::string writeParaviewPresets(const std::vector<VolumePropertyPreset>& presets);

} // namespace shapetf
