#pragma once
/// \file
/// 3D Slicer's volume-property presets, read and written.
///
/// Two forms:
///   - XML: any document whose elements named `VolumeProperty` carry the attributes `name`,
///     `scalarOpacity` ("count x0 a0 x1 a1 ...", count = number of values that follow),
///     `colorTransfer` ("count x0 r0 g0 b0 ..."), and optionally `gradientOpacity`, `interpolation`,
///     `shade`, `ambient`, `diffuse`, `specular`, `specularPower` (VTK's defaults when absent).
///     Slicer's presets.xml is such a file (a MRML scene of 31 VolumeProperty elements). Other
///     attributes (`effectiveRange`, `id`, ...) are ignored.
///   - .vp: Slicer's volume-property storage file (File > Add Data), nine lines: interpolation,
///     shade, diffuse, ambient, specular, specularPower, then scalar opacity, gradient opacity and
///     colour transfer in the "count values..." form. It has no name: the file's stem is used.
/// The form is told from the contents (XML starts with '<'), not from the file name.
///
/// Every number is parsed strictly (a token that is not wholly a number is an error), counts must
/// match the values that follow and be a multiple of 2 (opacity) or 4 (colour), and the preset is
/// then checked by validatePreset(). Errors throw shapetf::Error naming the file, the preset and
/// the value.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/io/VolumePropertyPreset.h>

#include <string>
#include <vector>

namespace shapetf {

/// Reads every preset of `path` (XML or .vp).
SHAPETF_EXPORT std::vector<VolumePropertyPreset> readSlicerPresets(const std::string& path);

/// The same from text; `fileName` names the source in messages (and gives a .vp its name).
SHAPETF_EXPORT std::vector<VolumePropertyPreset> parseSlicerPresets(const std::string& text,
                                                                     const std::string& fileName);

/// The preset called `name`; throws shapetf::Error listing the names there are when it is absent.
SHAPETF_EXPORT const VolumePropertyPreset& findPreset(const std::vector<VolumePropertyPreset>& presets,
                                                      const std::string& name, const std::string& fileName);

/// An XML document (`<MRML>` with one VolumeProperty element per preset), as in presets.xml.
SHAPETF_EXPORT std::string writeSlicerPresetXml(const std::vector<VolumePropertyPreset>& presets);

/// The nine-line .vp form of one preset.
SHAPETF_EXPORT std::string writeSlicerVp(const VolumePropertyPreset& preset);

} // namespace shapetf
