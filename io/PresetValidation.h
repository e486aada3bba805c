#pragma once
/// \file
/// The checks every preset reader applies before a preset reaches the model: at least one opacity
/// and one colour point, every number finite, positions non-decreasing, opacities and colour
/// components in [0, 1]. A failure throws shapetf::Error naming the file, the preset and the value.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/io/VolumePropertyPreset.h>

#include <string>

namespace shapetf {

/// Throws shapetf::Error, prefixed by presetContext(), when `preset` fails a check above.
SHAPETF_EXPORT void validatePreset(const VolumePropertyPreset& preset, const std::string& fileName);

/// "FILE, preset \"NAME\"": the prefix of every preset reader's messages.
SHAPETF_EXPORT std::string presetContext(const std::string& fileName, const std::string& presetName);

} // namespace shapetf
