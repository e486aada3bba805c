#pragma once
/// \file
/// SoVolumeSlicer: direct volume rendering by texture slicing (thesis 2.2.2) of the volume set by
/// the loader above it (SoLoadedVolumeElement), classified by the SoLut above it (SoLutElement).
///
/// The volume is drawn in its box: centred on the origin, dims * spacing millimetres (see
/// shapetf::volumeBox), under the current transformation. Each frame it cuts the box into slices:
///   - TEXTURE_3D: planes facing the viewer (view-aligned), sampled from a 3D texture; volumes
///     over GL_MAX_3D_TEXTURE_SIZE or maxBrickMegabytes are uploaded as several bricks;
///   - TEXTURE_2D: planes of the one of three object-aligned stacks of 2D textures closest to the
///     viewing direction (switching at 45 degrees), each plane blended from its two neighbouring
///     voxel layers by multi-texturing (intermediate slices), for GL without 3D textures; the
///     volume is held three times; no shading on this path.
/// In ALPHA compositing each slice stands by default for the slab of the ray between the samples
/// half a slice in front of and behind it, classified by pre-integration (Engel, Kraus, Ertl 2001;
/// core/PreIntegratedTable.h): a 2D table of the TF's integrals between any two values, built on
/// the CPU at each TF change, so steep TFs give no slice rings; or, with classification POST, from
/// the one sample on the slice (the table as a texture, read after interpolation). MIP and AIP
/// always classify post. A TF change uploads only the tables, never the volume; data keeps its full
/// precision (16-bit textures, 8-bit only for data whose values all fit in 8 bits). Opacities are
/// corrected for each fragment's own distance between slices along its ray (perspective cameras
/// included; a LUT alpha is that of a layer opacityUnitDistance thick). Active SoClipPlanes clip the
/// volume (the first 8); opaque geometry drawn before the volume hides what is behind it (slices
/// stop at the frame's depth); the volume writes no depth, and with every transparency type but
/// SORTED_LAYERS_BLEND it is drawn after the scene's opaque geometry wherever it stands in the
/// graph (SoTFVolumeShape), so opaque geometry after it in the graph is handled alike. Slices are accumulated in a float buffer and composited over what is already drawn. See
/// core/Compositing.h, core/Classification.h and core/PreIntegratedTable.h for the exact
/// definitions, which the CPU reference (core/ReferenceCompositor.h) repeats.
///
/// Fields:
///   - compositing (SoSFEnum Compositing): ALPHA (emission-absorption, back to front), MIP
///     (maximum intensity), AIP (average intensity). Default ALPHA.
///   - textureMode (SoSFEnum TextureMode): TEXTURE_3D or TEXTURE_2D, see above. Default TEXTURE_3D.
///   - numSlices (SoSFInt32): slices across the volume; 0 = automatic, from SoComplexity::value c:
///     about 2 c slices per voxel along the view (c = 0.5, Coin's default, gives one per voxel),
///     except for PREINTEGRATED ALPHA on TEXTURE_3D (without a 2D TF), which gets half that (one
///     slab per two voxels at c = 0.5) and, with slabSamples 0, 6 samples per slab: the same 3
///     samples per voxel along each ray as one slice per voxel with 3 slab samples, from half the
///     fragments (docs/rendering.md, "Quality": 41-54 dB at 0.7-1.0x the POST frame time). POST,
///     MIP, AIP and TEXTURE_2D keep 2 c per voxel. Values below 0 are taken as 0, above 8192 as
///     8192, with a warning. Default 0.
///   - interacting (SoSFBool): TRUE while the user drags (set by viewers and editors): then at most
///     interactiveSlices slices are drawn. Default FALSE.
///   - interactiveSlices (SoSFInt32): slices while interacting; values below 1 are taken as 1.
///     Default 64.
///   - shading (SoSFBool): gradient-based Blinn-Phong shading with a headlight (ALPHA, TEXTURE_3D
///     only), at the slice's sample (the slab's centre). Default FALSE.
///   - classification (SoSFEnum Classification): PREINTEGRATED (slabs, see above) or POST (one
///     sample per slice); ALPHA only, MIP and AIP ignore it. Default PREINTEGRATED.
///   - preIntegrationQuality (SoSFFloat): in [0, 1] (clamped, with a warning; NaN gives 0.5): the
///     pre-integrated table has one grid point per LUT entry that the volume's values span, at
///     least 256 and at most 256, 512, 1024 grid points for quality 0, 0.5, 1 (12- and 16-bit data;
///     8-bit data always gets 256). Default 0.5.
///   - slabSamples (SoSFInt32): pre-integrated slabs are classified as this many shorter slabs,
///     from slabSamples + 1 samples along the ray (the ends and points between), composited front
///     to back in the fragment: the data's deviation from a straight line inside the slab is then
///     sampled too, at the cost of the extra samples and table reads (no extra fragments); k times
///     the slab samples sample each ray where k times the slices would. 0 = automatic: 6 where
///     numSlices is 0 on TEXTURE_3D (two-voxel slabs, see numSlices), else 3 (getSlabSamples()
///     tells which). In [0, 64] (clamped with a warning; 64 so that a reference of 8x the automatic
///     6 samples can be rendered). Default 0.
///   - jitter (SoSFBool): PREINTEGRATED only: shifts every slab of a pixel's ray by the same
///     per-pixel fraction in [-1/2, 1/2) of the slice distance (core/RayCastView.h's jitterOffset
///     hash, fixed per pixel, so still images are reproducible): the slabs still tile the ray, and
///     the sampling error becomes noise instead of rings. POST ignores it. Default FALSE
///     (docs/rendering.md, "Quality": it measured no gain in PSNR).
///   - opacityUnitDistance (SoSFFloat): millimetres (object space) of material that a LUT alpha
///     stands for: a sample or slab of length t gets 1 - (1 - alpha)^(t / opacityUnitDistance), as
///     VTK's ScalarOpacityUnitDistance. 0 = the smallest voxel spacing (one voxel), so a TF keeps
///     its look across volumes of different resolution only when it is set. Values below 0, infinite or
///     NaN are taken as 0 with a warning. Default 0.
///   - skipEmptySpace (SoSFBool): do not draw bricks whose value range the LUT maps to alpha 0
///     (updated on every LUT change from per-brick min/max); when over 90% of the bricks are
///     visible the whole box is drawn instead (same image, fewer triangles). Default TRUE.
///   - brickSize (SoSFInt32): edge of the empty-space bricks in voxels, in [4, 256]. Default 16.
///   - maxBrickMegabytes (SoSFFloat): largest single 3D texture in MiB (1 MiB = 2^20 bytes); larger
///     volumes are uploaded as bricks. In [0.01, 1048576] (outside: clamped with a warning; NaN
///     gives 512). Default 512.
///   - interpolation (SoSFEnum Interpolation): how samples are reconstructed between voxel centres,
///     in every mode (ALPHA, MIP, AIP), both classifications and for the shading normal. LINEAR:
///     GL's trilinear filter. CUBIC: the uniform cubic B-spline (core/CubicSampling.h; C2, no
///     overshoot, 4^3 voxels a sample, read as 8 trilinear fetches, and its analytic gradient for
///     shading, 24 more): it removes the concentric "wood-grain" rings that follow the voxel grid
///     where a narrow TF band (e.g. cta_01's vessel trapezoid) meets a sharp edge (the inner skull),
///     which more slices, POST or PREINTEGRATED cannot remove (docs/rendering.md, "Voxel-grid
///     rings"). Cost on llvmpipe: see that section (several times the frame of LINEAR). While
///     interacting is TRUE frames sample LINEAR. TEXTURE_3D only: TEXTURE_2D draws LINEAR with a
///     one-time warning (bilinear layers blended along the stack cannot give the B-spline). Empty-
///     space bricks are drawn for CUBIC when they or a neighbour are visible (a cubic sample reads
///     two voxels beyond its brick). With several texture bricks, a cubic sample within two voxels
///     of a brick seam reads the brick's edge voxels instead of its neighbour's (one voxel of
///     overlap), a seam below the 8-bit output where the data is smooth there. The gradient
///     magnitude of a 2D TF stays trilinear. Default LINEAR (the frame-time bound of issue 11;
///     iv/networks/pca.iv, with jitter, and `shapetf render` ask CUBIC for their still frames).
///
/// 2D transfer functions (value x gradient magnitude): when the SoLut above holds a 2D table
/// (gradientEntries > 1), the TEXTURE_3D path classifies each sample post with it
/// (core/Classification2D.h), in every compositing mode, shading unchanged; the gradient
/// magnitude (core/GradientVolume.h) comes from an SoGradientVolume above for this volume, else it
/// is computed here once per volume, and is uploaded next to the value texture once (same bricks,
/// same 8/16-bit form); a TF change uploads only the 2D table. PREINTEGRATED then falls back to
/// POST with a one-time warning (pre-integration in 2D would need a 4D table, or one 2D table per
/// gradient band), and TEXTURE_2D classifies with the table's value envelope (1D), with a one-time
/// warning. See docs/tf2d-rendering.md.
///
/// The node is a shape (SoTFVolumeShape, nodes/SoTFVolumeShape.h): its bounding box is the
/// (oriented) volume box, SoCallbackAction sees the box's 12 triangles, SoRayPickAction picks the
/// first sample whose LUT opacity reaches pickThreshold and returns an SoTFVolumeDetail (voxel
/// index, value in data units, RGBA, position), SoDrawStyle LINES and POINTS draw the box's edges
/// and corners instead of the volume, and the volume is drawn as a transparent shape after the
/// scene's opaque geometry, wherever the node stands in the graph (every transparency type but
/// SORTED_LAYERS_BLEND, see SoTFVolumeShape).
///
///   - pickThreshold (SoSFFloat, from SoTFVolumeShape): LUT alpha in [0, 1] at which a pick ray
///     stops (also alpha > 0); outside or NaN: clamped (NaN to 0) with a warning. Default 0.1.
///
/// Without a volume, without a LUT or with an empty LUT it draws nothing. Statistics of its GPU
/// work (uploads, bricks, bytes) are available through getStatistics().
///
/// File format / defaults:
/// \code
/// SoVolumeSlicer {
///   pickThreshold 0.1
///   compositing ALPHA
///   textureMode TEXTURE_3D
///   numSlices 0
///   interacting FALSE
///   interactiveSlices 64
///   shading FALSE
///   classification PREINTEGRATED
///   preIntegrationQuality 0.5
///   slabSamples 0
///   jitter FALSE
///   opacityUnitDistance 0
///   skipEmptySpace TRUE
///   brickSize 16
///   maxBrickMegabytes 512
///   interpolation LINEAR
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/nodes/SoTFVolumeShape.h>
#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/PreIntegratedTable.h>
#include <ShapeTF/core/RenderStatistics.h>
#include <ShapeTF/core/Volume.h>

#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/nodes/SoSubNode.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shapetf::internal {
class SlicerContexts;
class SlicerGradient;
struct SliceRequest;
}

/// Texture-slicing volume renderer; see the file description for the fields.
class SHAPETF_EXPORT SoVolumeSlicer : public SoTFVolumeShape {
  SO_NODE_HEADER(SoVolumeSlicer);

public:
  /// Values of the compositing field.
  enum Compositing {
    ALPHA, ///< emission-absorption, back to front
    MIP,   ///< maximum intensity projection
    AIP    ///< average intensity projection
  };
  /// Values of the textureMode field.
  enum TextureMode {
    TEXTURE_3D, ///< view-aligned slices of a 3D texture
    TEXTURE_2D  ///< object-aligned 2D texture stacks
  };
  /// Values of the classification field.
  enum Classification {
    POST,         ///< one LUT entry per slice sample
    PREINTEGRATED ///< pre-integrated slabs (ALPHA)
  };
  /// Values of the interpolation field.
  enum Interpolation {
    LINEAR, ///< trilinear (GL's filter)
    CUBIC   ///< cubic B-spline, core/CubicSampling.h (TEXTURE_3D)
  };

  /// Registers the class (and SoTFVolumeShape, SoGradientVolumeElement).
  static void initClass();
  /// A node with the defaults of the file description.
  SoVolumeSlicer();
  SoVolumeSlicer(const SoVolumeSlicer&) = delete;
  SoVolumeSlicer& operator=(const SoVolumeSlicer&) = delete;

  /// ALPHA, MIP or AIP. Default ALPHA.
  SoSFEnum compositing;
  /// TEXTURE_3D or TEXTURE_2D. Default TEXTURE_3D.
  SoSFEnum textureMode;
  /// Slices across the volume, 0 = automatic (SoComplexity), in [0, 8192]. Default 0.
  SoSFInt32 numSlices;
  /// TRUE while the user drags: at most interactiveSlices slices, linear samples. Default FALSE.
  SoSFBool interacting;
  /// Slices while interacting, at least 1. Default 64.
  SoSFInt32 interactiveSlices;
  /// Blinn-Phong headlight shading (ALPHA, TEXTURE_3D). Default FALSE.
  SoSFBool shading;
  /// PREINTEGRATED or POST (ALPHA only). Default PREINTEGRATED.
  SoSFEnum classification;
  /// Pre-integrated table resolution in [0, 1]. Default 0.5.
  SoSFFloat preIntegrationQuality;
  /// Samples per pre-integrated slab, 0 = automatic, in [0, 64]. Default 0.
  SoSFInt32 slabSamples;
  /// Per-pixel shift of the pre-integrated slabs. Default FALSE.
  SoSFBool jitter;
  /// Millimetres of material a LUT alpha stands for, 0 = one voxel. Default 0.
  SoSFFloat opacityUnitDistance;
  /// Skip bricks the LUT makes transparent. Default TRUE.
  SoSFBool skipEmptySpace;
  /// Empty-space brick edge in voxels, in [4, 256]. Default 16.
  SoSFInt32 brickSize;
  /// Largest single 3D texture in MiB, in [0.01, 1048576]. Default 512.
  SoSFFloat maxBrickMegabytes;
  /// LINEAR or CUBIC reconstruction of samples and shading gradients (TEXTURE_3D, still frames).
  /// Default LINEAR.
  SoSFEnum interpolation;

  /// Counters of the GPU work so far (summed over GL contexts) and of the last frame.
  const shapetf::RenderStatistics& getStatistics() const { return statistics_; }
  /// GL contexts that hold this node's textures and programs now (they are freed when Coin
  /// destroys a context).
  int getContextCount() const;
  /// The slab samples that a pre-integrated frame uses with the current fields: slabSamples in
  /// [1, 64], or for slabSamples 0 the automatic count (6 with numSlices 0 on TEXTURE_3D, else 3);
  /// the CPU reference (tests) and benchmarks read it so they compare the same definition.
  int getSlabSamples() const;

  /// Draws the volume (see the file description).
  void GLRender(SoGLRenderAction* action) override;

protected:
  ~SoVolumeSlicer() override;

private:
  void updateBricks(const std::shared_ptr<const shapetf::Volume>& volume, std::uint64_t volumeRevision,
                    const std::shared_ptr<const shapetf::Classification>& table, std::uint64_t tableRevision);
  std::shared_ptr<const shapetf::PreIntegratedTable> preIntegratedTable(const std::shared_ptr<const shapetf::Volume>& volume,
                                                                       const std::shared_ptr<const shapetf::Classification>& table,
                                                                       std::uint64_t tableRevision);
  void warn(const std::string& message);
  void postFrameWarnings();
  // Whether this frame samples with the cubic B-spline (warns when TEXTURE_2D cannot).
  bool cubicFrame(const shapetf::internal::SliceRequest& request);

  std::unique_ptr<shapetf::internal::SlicerContexts> contexts_;
  std::unique_ptr<shapetf::internal::SlicerGradient> gradient2D_; // 2D TFs, internal/SlicerGradient.h
  shapetf::RenderStatistics statistics_;
  shapetf::BrickGrid grid_;
  std::weak_ptr<const shapetf::Volume> gridVolume_;
  std::uint64_t gridGeneration_ = 0;
  std::uint64_t gridRevision_ = 0;
  int gridBrickSize_ = 0;
  std::uint64_t visibleTableRevision_ = 0;
  const shapetf::Classification* visibleTable_ = nullptr;
  std::vector<char> visible_;
  std::vector<char> dilated_; // visible_ grown by one brick (cubic frames)
  // The pre-integrated table and what it was built from.
  std::shared_ptr<const shapetf::PreIntegratedTable> preTable_;
  const shapetf::Classification* preTableSource_ = nullptr;
  std::uint64_t preTableSourceRevision_ = 0;
  std::uint64_t preTableGridGeneration_ = 0;
  int preTableSize_ = 0;
  std::uint64_t preTableRevision_ = 0;
  std::string frameWarnings_;
  std::string lastWarning_;
};
