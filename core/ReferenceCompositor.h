#pragma once
/// \file
/// A CPU reference of the texture-slicing renderer: for every pixel it follows the pixel's ray,
/// samples the volume exactly where the ray crosses each slice plane inside the volume box
/// (trilinear, with the texture conventions of GL: voxel centres at (i + 0.5) / dims, clamped at
/// the faces), classifies through the same table with the same opacity correction and composites
/// as core/Compositing.h defines. The image tests compare the GL image with it (PSNR).
///
/// Pre-integrated classification here evaluates each slab's integrals exactly at its two sample
/// values (PreIntegratedTable::slab), where the GL looks them up in the bilinearly filtered grid;
/// so a GL/reference comparison also measures the table's resolution. A pre-integrated slab is the
/// part of the ray within half a plane spacing of its plane, clipped to the volume box (planes
/// just outside the box contribute their slab's inside part), as core/Compositing.h defines.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>
#include <ShapeTF/core/Compositing.h>
#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/core/Vec3.h>
#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace shapetf {

/// A ray in the volume's object space.
struct Ray {
  Vec3 origin;    ///< where it starts (millimetres)
  Vec3 direction; ///< need not be unit length
};

/// The pixels of a reference image and their rays.
struct ReferenceView {
  int width = 0;  ///< pixels per row
  int height = 0; ///< rows
  /// The ray through the centre of pixel (x, y), y counted from the bottom row, in the volume's
  /// object space (the space of volumeBox()).
  std::function<Ray(int x, int y)> rayThroughPixel;
};

/// What a scene adds to the volume: everything optional.
struct ReferenceOptions {
  /// Alpha: one LUT entry per plane crossing (Post) or the slab around it (PreIntegrated).
  ClassificationMode classification = ClassificationMode::Post;
  /// Pre-integrated: each slab is classified as this many shorter slabs (at least 1).
  int subSlabs = 1;
  /// Pre-integrated: pixel (x, y)'s slabs shift along its ray by (jitterOffset(x, y) - 1/2) of
  /// their length (core/RayCastView.h), as SoVolumeSlicer's jitter does.
  bool jitter = false;
  /// Thickness (mm) that a LUT alpha stands for; <= 0: the smallest voxel spacing.
  float referenceThickness = 0.0f;
  /// Clip planes in object space, (a, b, c, d): samples with a x + b y + c z + d < 0 are dropped.
  std::vector<std::array<float, 4>> clipPlanes;
  /// Opaque geometry: for pixel (x, y) the ray parameter t (origin + t direction) of the nearest
  /// opaque surface; samples at t >= it are hidden. Unset: nothing hides the volume.
  std::function<float(int x, int y)> depthLimit;
  /// The frame the volume is composited over (RGB bytes, the image's size and layout), instead
  /// of the uniform background; NULL: the uniform background.
  const std::vector<std::uint8_t>* backgroundImage = nullptr;
  /// 2D classification: the gradient magnitude volume of `volume` (core/GradientVolume.h, the
  /// same grid). With it and a table that carries a 2D table (Classification::gradientTable) every
  /// sample is classified by classify2D() at its trilinear value and trilinear magnitude, in every
  /// mode, and Alpha classifies post even when PreIntegrated is asked (as SoVolumeSlicer does).
  /// NULL, or a 1D table: the 1D table (for a 2D table, its value envelope).
  const Volume* gradient = nullptr;
  /// Reconstruction of every sample value and of the shading normal: trilinear, or the cubic
  /// B-spline of core/CubicSampling.h (value and analytic gradient), as SoVolumeSlicer's
  /// interpolation field. The 2D classification's gradient magnitude stays trilinear.
  Interpolation interpolation = Interpolation::Linear;
};

/// The image as RGB bytes, rows bottom to top (the layout of SoOffscreenRenderer::getBuffer()).
/// The opacity reference thickness is the smallest voxel spacing. Sample positions are the
/// planes' crossings; their thickness along a ray is planes.spacing / |cos(ray, normal)|.
SHAPETF_EXPORT std::vector<std::uint8_t> compositeReference(const Volume& volume, const Classification& table,
                                                            const SlicePlanes& planes, CompositingMode mode,
                                                            const ShadingParameters& shading, const ReferenceView& view,
                                                            Rgb background);
/// The same with the scene's additions. Throws shapetf::Error when backgroundImage has the wrong size.
SHAPETF_EXPORT std::vector<std::uint8_t> compositeReference(const Volume& volume, const Classification& table,
                                                            const SlicePlanes& planes, CompositingMode mode,
                                                            const ShadingParameters& shading, const ReferenceView& view,
                                                            Rgb background, const ReferenceOptions& options);

/// Trilinear sample, in stored-value units, at texture coordinate t of the volume (GL conventions).
SHAPETF_EXPORT float sampleTrilinear(const Volume& volume, Vec3 t);

/// Peak signal-to-noise ratio of two equally long byte images, in dB (peak 255); +infinity when
/// they are identical. Throws shapetf::Error when the sizes differ or are zero.
SHAPETF_EXPORT double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

} // namespace shapetf
