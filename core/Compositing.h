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
/// Pre-integrated Alpha: a slice at ray point p stands for the slab from p - L/2 to p + L/2 along
/// the ray (L the distance between planes along this ray), classified from the samples at its two
/// ends; neighbouring slabs abut, so the planes cover the same stretch of the ray as with Post.
/// Shading multiplies the slab's premultiplied colour as it does a sample's, with the normal at p:
/// rgb' = min(rgb * (ambient + diffuse |n.l|) + specular |n.h|^shininess * alpha, alpha).
///
/// Shading (optional, Alpha only): Blinn-Phong with a headlight, the normal from central
/// differences of the data one voxel apart (scaled by the spacing), two-sided:
/// c' = c * (ambient + diffuse * |n.l|) + specular * |n.h|^shininess, h = l for a headlight;
/// where the gradient is too small to define a normal (below gradientThreshold, in stored-value
/// units per millimetre) c stays unshaded.

namespace shapetf {

enum class CompositingMode { Alpha, Mip, Aip };

/// How Alpha compositing classifies: Post, one sample per slice (core/Classification.h), or
/// PreIntegrated, the slab between the samples half a slice in front of and behind the slice
/// (core/PreIntegratedTable.h). Mip and Aip always classify post.
enum class ClassificationMode { Post, PreIntegrated };

struct ShadingParameters {
  bool enabled = false;
  float ambient = 0.3f;
  float diffuse = 0.7f;
  float specular = 0.25f;
  float shininess = 16.0f;
  float gradientThreshold = 1e-3f;
};

} // namespace shapetf
