#pragma once
/// \file
/// What the volume renderers composite and how, shared by the GL renderer and the CPU reference.
///
/// Every sample is classified (core/Classification.h) into colour c and opacity a and enters the
/// accumulation as the premultiplied (c * a', a'):
///   - Alpha: emission-absorption, back to front, "over": C = c a' + (1 - a') C, with a' the
///     opacity corrected for the distance between samples along the ray;
///   - Mip: maximum intensity projection, per channel maximum of (c a, a) with the table's a;
///   - Aip: average intensity projection, the sum of (c a, a) / (number of slice planes), i.e. the
///     mean over all planes across the volume (planes a ray does not meet count as zero).
/// The pixel is then C + (1 - A) * background.
///
/// Shading (optional, Alpha only): Blinn-Phong with a headlight, the normal from central
/// differences of the data one voxel apart (scaled by the spacing), two-sided:
/// c' = c * (ambient + diffuse * |n.l|) + specular * |n.h|^shininess, h = l for a headlight;
/// where the gradient is too small to define a normal (below gradientThreshold, in stored-value
/// units per millimetre) c stays unshaded.

namespace shapetf {

enum class CompositingMode { Alpha, Mip, Aip };

struct ShadingParameters {
  bool enabled = false;
  float ambient = 0.3f;
  float diffuse = 0.7f;
  float specular = 0.25f;
  float shininess = 16.0f;
  float gradientThreshold = 1e-3f;
};

} // namespace shapetf
