#pragma once
/// \file
/// SoVolumeRaycaster: direct volume rendering by ray casting, one ray per pixel, of the volume set
/// by the loader above it (SoLoadedVolumeElement), classified by the SoLut above it
/// (SoLutElement). A sibling of SoVolumeSlicer with the same inputs: a network switches renderer
/// by replacing one node.
///
/// The volume is drawn in its box (centred on the origin, dims * spacing millimetres, see
/// shapetf::volumeBox) under the current transformation: the rays come from Coin's model, viewing
/// and projection matrices and the viewport, so a transform or an orientation matrix pushed before
/// the node moves the volume. Each ray samples the box at a fixed distance (core/RayCastView.h),
/// classifies with the same LUT as the slicer: by default pre-integrated (the slab between two
/// consecutive samples, core/PreIntegratedTable.h; a 2D table rebuilt on the CPU at a LUT change,
/// so steep TFs give fewer sampling rings), or post-classified (core/Classification.h, the opacity
/// corrected for the real step); it composites front to back, stops early once opaque, and
/// leaps over cells of 2^3 or 4^3 voxels (RayCaster::cellSizeFor) that the LUT makes transparent
/// (rebuilt on a LUT change). The
/// active SoClipPlane nodes cut the rays in object space, and opaque geometry drawn before the
/// node ends them (its depth is read back; with every transparency type but SORTED_LAYERS_BLEND the
/// node is drawn after the scene's opaque geometry wherever it stands, SoTFVolumeShape), so the volume shows in front of and behind other
/// geometry correctly. The result is blended "over" what is drawn; no depth is written.
///
/// Two backends give the same image (>= 40 dB apart; tests/image/TestVolumeRaycaster.cpp):
///   - CPU: core/RayCaster on all cores, drawn as a textured quad over the viewport. Fast where GL
///     is a software rasterizer;
///   - GPU: the same rays in a GLSL fragment shader over the 3D texture, with an occupancy 3D
///     texture for the leaping. Needs GLSL 1.30, float textures and the volume in one 3D texture
///     (otherwise the frame falls back to the CPU with a warning). Pre-integration reads the
///     CPU-built table as a 2D float texture (uploaded once per table).
///
/// Fields:
///   - compositing (SoSFEnum Compositing): ALPHA (emission-absorption), MIP (maximum intensity),
///     AIP (average intensity, the mean over the box's depth along the ray). Default ALPHA.
///   - sampleDistance (SoSFFloat): distance between samples along a ray in voxels (the smallest
///     spacing), in [0.05, 16]; outside: clamped with a warning. Default 1.
///   - terminationThreshold (SoSFFloat): ALPHA rays stop once their opacity reaches this, in
///     [0.5, 1] (1: only when fully opaque); outside: clamped with a warning. Default 0.99.
///   - skipEmptySpace (SoSFBool): leap over transparent cells. Default TRUE.
///   - shading (SoSFBool): gradient Blinn-Phong with a headlight, as the slicer (ALPHA only).
///     Default FALSE.
///   - classification (SoSFEnum Classification): PREINTEGRATED (slabs between consecutive
///     samples, see above) or POST (one LUT entry per sample); ALPHA only, MIP and AIP ignore it.
///     Default PREINTEGRATED.
///   - preIntegrationQuality (SoSFFloat): in [0, 1] (clamped, with a warning; NaN gives 0.5): the
///     pre-integrated table has one grid point per LUT entry that the volume's values span, at
///     least 256 and at most 256, 512, 1024 grid points for quality 0, 0.5, 1 (8-bit data always
///     gets 256); as SoVolumeSlicer's. Default 0.5.
///   - jitter (SoSFBool): offset each ray's first sample by a fixed per-pixel fraction of a step
///     (noise instead of the rings of a fixed lattice; the same every frame). Default FALSE.
///   - interacting (SoSFBool): TRUE while the user drags: samples interactiveSampleDistance apart
///     and, with interactiveHalfResolution, half the pixels along each axis, magnified (CPU only).
///     Default FALSE.
///   - interactiveSampleDistance (SoSFFloat): sample distance while interacting, voxels, in
///     [0.05, 16] (clamped with a warning). Default 2.
///   - interactiveHalfResolution (SoSFBool): see interacting. Default TRUE.
///   - backend (SoSFEnum Backend): AUTO (the CPU where GL_RENDERER names a software rasterizer such
///     as llvmpipe, otherwise the GPU), GPU, CPU. Default AUTO.
///   - interpolation (SoSFEnum Interpolation): reconstruction of every sample between voxel centres
///     (ALPHA, MIP, AIP; POST and PREINTEGRATED) and of the shading normal. LINEAR: trilinear.
///     CUBIC: the uniform cubic B-spline of core/CubicSampling.h (C2, no overshoot, 4^3 voxels a
///     sample; the GPU reads them as 8 trilinear fetches, the CPU directly; the normal is the
///     spline's analytic gradient), which removes the voxel-grid "wood-grain" rings of narrow TF
///     bands at sharp edges (docs/rendering.md, "Voxel-grid rings"); empty-space leaping then
///     treats a cell as empty only when its neighbours are too. Cost on llvmpipe: several times
///     the LINEAR frame (that section). Frames while interacting sample LINEAR, so dragging stays
///     as fast as before. Default LINEAR (the frame-time bound of issue 11; iv/networks/pca.iv
///     and `shapetf render` ask CUBIC for their still frames).
///   - edgeRefinement (SoSFInt32): edge refinement's sub-steps K (core/RayCastView.h, "Edge
///     refinement"): an ALPHA step whose two samples' LUT positions differ by more than
///     edgeThreshold (a steep edge, e.g. bone next to soft tissue) is split into K equal sub-steps,
///     the data sampled at the K - 1 inner points (same interpolation) and each sub-step classified
///     (pre-integrated or post, the opacity for its length) and shaded on its own: the narrow TF
///     bands that such a step crosses no longer depend on where the samples fall (no rings), at the
///     cost of K - 1 samples per refined step only. 1: off. In [1, 16]; outside: clamped with a
///     warning. Frames while interacting do not refine. MIP and AIP ignore it. Default 3.
///   - edgeThreshold (SoSFFloat): the difference of the two samples' values, as a fraction of the
///     LUT's data range (SoLut's dataRange; for a 4096 HU range 0.02 is 82 HU), above which a step
///     is refined; in [0, 1] (0: every step whose values differ); outside: clamped with a warning,
///     NaN: the default with a warning. Default 0.02.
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
/// Without a volume, without a LUT or with an empty LUT it draws nothing. A 2D table of the SoLut
/// (gradientEntries > 1) is drawn with its value envelope (per value the largest opacity over the
/// gradient magnitudes), with a warning (SoDebugError) once per LUT change.
///
/// File format / defaults:
/// \code
/// SoVolumeRaycaster {
///   pickThreshold 0.1
///   compositing ALPHA
///   sampleDistance 1
///   terminationThreshold 0.99
///   skipEmptySpace TRUE
///   shading FALSE
///   classification PREINTEGRATED
///   preIntegrationQuality 0.5
///   jitter FALSE
///   interacting FALSE
///   interactiveSampleDistance 2
///   interactiveHalfResolution TRUE
///   backend AUTO
///   interpolation LINEAR
///   edgeRefinement 3
///   edgeThreshold 0.02
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/nodes/SoTFVolumeShape.h>
#include <ShapeTF/core/RayCaster.h>
#include <ShapeTF/core/RenderStatistics.h>

#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/nodes/SoSubNode.h>

#include <memory>
#include <string>
#include <vector>

namespace shapetf::internal {
class RaycastContexts;
}

/// Ray-casting volume renderer; see the file description for the fields.
class SHAPETF_EXPORT SoVolumeRaycaster : public SoTFVolumeShape {
  SO_NODE_HEADER(SoVolumeRaycaster);

public:
  /// Values of the compositing field.
  enum Compositing {
    ALPHA, ///< emission-absorption, front to back
    MIP,   ///< maximum intensity projection
    AIP    ///< average intensity projection
  };
  /// Values of the backend field.
  enum Backend {
    AUTO, ///< CPU on a software rasterizer, else GPU
    GPU,  ///< the GLSL ray caster
    CPU   ///< core/RayCaster on all cores
  };
  /// Values of the classification field.
  enum Classification {
    POST,         ///< one LUT entry per sample
    PREINTEGRATED ///< the slab between consecutive samples (ALPHA)
  };
  /// Values of the interpolation field.
  enum Interpolation {
    LINEAR, ///< trilinear
    CUBIC   ///< cubic B-spline, core/CubicSampling.h
  };

  /// Registers the class (and SoTFVolumeShape).
  static void initClass();
  /// A node with the defaults of the file description.
  SoVolumeRaycaster();
  SoVolumeRaycaster(const SoVolumeRaycaster&) = delete;
  SoVolumeRaycaster& operator=(const SoVolumeRaycaster&) = delete;

  /// ALPHA, MIP or AIP. Default ALPHA.
  SoSFEnum compositing;
  /// Voxels between samples along a ray, in [0.05, 16]. Default 1.
  SoSFFloat sampleDistance;
  /// ALPHA rays stop at this opacity, in [0.5, 1]. Default 0.99.
  SoSFFloat terminationThreshold;
  /// Leap over transparent cells. Default TRUE.
  SoSFBool skipEmptySpace;
  /// Blinn-Phong headlight shading (ALPHA). Default FALSE.
  SoSFBool shading;
  /// PREINTEGRATED or POST (ALPHA only). Default PREINTEGRATED.
  SoSFEnum classification;
  /// Pre-integrated table resolution in [0, 1]. Default 0.5.
  SoSFFloat preIntegrationQuality;
  /// Per-pixel offset of the first sample. Default FALSE.
  SoSFBool jitter;
  /// TRUE while the user drags: coarser steps, half resolution, linear samples. Default FALSE.
  SoSFBool interacting;
  /// Sample distance while interacting, in [0.05, 16]. Default 2.
  SoSFFloat interactiveSampleDistance;
  /// Half the pixels per axis while interacting (CPU). Default TRUE.
  SoSFBool interactiveHalfResolution;
  /// AUTO, GPU or CPU. Default AUTO.
  SoSFEnum backend;
  /// LINEAR or CUBIC reconstruction of samples and shading gradients (still frames). Default LINEAR.
  SoSFEnum interpolation;
  /// Sub-steps of a step across a steep edge, in [1, 16] (1: off). Default 3.
  SoSFInt32 edgeRefinement;
  /// Value difference (fraction of the LUT's data range) above which a step is refined, in [0, 1]. Default 0.02.
  SoSFFloat edgeThreshold;

  /// The default of edgeRefinement.
  static constexpr int kDefaultEdgeRefinement = 3;
  /// The default of edgeThreshold.
  static constexpr float kDefaultEdgeThreshold = 0.02f;

  /// GPU uploads and frames (summed over contexts).
  const shapetf::RenderStatistics& getStatistics() const { return statistics_; }
  /// The CPU caster's preparation and frame times (its occupancy also feeds the GPU path).
  shapetf::RayCasterStatistics getCasterStatistics() const;
  /// The backend that drew the last frame (GPU or CPU; AUTO before the first frame).
  Backend getLastBackend() const { return lastBackend_; }
  /// GL_RENDERER of the context of the last frame (what AUTO decided on).
  const std::string& getLastRendererName() const { return lastRenderer_; }
  /// GL contexts that hold this node's textures and programs now.
  int getContextCount() const;

  /// Draws the volume (see the file description).
  void GLRender(SoGLRenderAction* action) override;

protected:
  ~SoVolumeRaycaster() override;

private:
  float checkedField(const SoSFFloat& field, const char* name, float lo, float hi, float fallback);
  void warn(const std::string& message);
  void postFrameWarnings();
  void warnTwoDimensionalTable(const shapetf::Classification& table, std::uint64_t revision);

  std::unique_ptr<shapetf::internal::RaycastContexts> contexts_;
  std::unique_ptr<shapetf::RayCaster> caster_;
  shapetf::RenderStatistics statistics_;
  std::vector<std::uint8_t> image_;
  Backend lastBackend_ = AUTO;
  std::string lastRenderer_;
  std::string frameWarnings_;
  std::string lastWarning_;
  std::uint64_t warned2DRevision_ = 0; // the LUT revision whose 2D table was last warned about
};
