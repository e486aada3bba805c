#pragma once
// `shapetf render --tf FILE` with a 2D transfer function (value x gradient magnitude, issue 16):
// the file's SoTFParams2D through SoGradientVolume, SoLUT2D and SoLut to the volume node.

#include <string>

class SoNode;
class SoSeparator;
class SoTFParams2D;

namespace shapetf::cli {

/// The first SoTFParams2D of `path`, referenced (unref it when done), when the file holds one and
/// no SoTFParams1D; NULL when it holds no SoTFParams2D (the 1D reader then reports that file).
/// Throws UsageError naming the file for a file holding both kinds, and with SoTFParams2D::readFile's
/// message (field and value) for a 2D description that does not check.
SoTFParams2D* loadTransferFunction2D(const std::string& path);

/// SoGradientVolume -> SoLut (arrays from an SoLUT2D of `params`, M = gradientEntries rows,
/// bitsUsed, dataRange and gradientRange connected from `params`) -> `volumeNode`, in a new
/// separator (refcount 0). `volumeNode` is an SoVolumeSlicer or an SoVolumeRaycaster (then without
/// SoGradientVolume: the ray caster classifies with the table's value envelope only).
SoSeparator* tf2DNetwork(SoTFParams2D* params, SoNode* volumeNode, int gradientEntries);

/// When `root` holds an SoVolumeRaycaster and an SoLut with a 2D table (gradientEntries > 1), says
/// on stderr that the ray caster draws the table's value envelope, not the 2D classification, and
/// returns true.
bool warnRaycasterWith2DTable(SoNode* root);

} // namespace shapetf::cli
