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
/// Samples are classified after interpolation (post-classification, GLSL) with the LUT as a
/// texture, so a TF change uploads only the LUT; data keeps its full precision (16-bit textures,
/// 8-bit only for data whose values all fit in 8 bits). Opacities are corrected for the distance
/// between slices along the ray (a LUT alpha is that of one voxel, the smallest spacing). Slices
/// are accumulated in a float buffer and composited over what is already drawn; the volume does
/// not depth-test against other geometry. See core/Compositing.h and core/Classification.h for the
/// exact definitions, which the CPU reference (core/ReferenceCompositor.h) repeats.
///
/// Fields:
///   - compositing (SoSFEnum Compositing): ALPHA (emission-absorption, back to front), MIP
///     (maximum intensity), AIP (average intensity). Default ALPHA.
///   - textureMode (SoSFEnum TextureMode): TEXTURE_3D or TEXTURE_2D, see above. Default TEXTURE_3D.
///   - numSlices (SoSFInt32): slices across the volume; 0 = from SoComplexity::value c: about
///     2 c slices per voxel along the view (c = 0.5, Coin's default, gives one per voxel). Values
///     below 0 are taken as 0, above 8192 as 8192, with a warning. Default 0.
///   - interacting (SoSFBool): TRUE while the user drags (set by viewers and editors): then at most
///     interactiveSlices slices are drawn. Default FALSE.
///   - interactiveSlices (SoSFInt32): slices while interacting; values below 1 are taken as 1.
///     Default 64.
///   - shading (SoSFBool): gradient-based Blinn-Phong shading with a headlight (ALPHA, TEXTURE_3D
///     only). Default FALSE.
///   - skipEmptySpace (SoSFBool): do not draw bricks whose value range the LUT maps to alpha 0
///     (updated on every LUT change from per-brick min/max); when over 90% of the bricks are
///     visible the whole box is drawn instead (same image, fewer triangles). Default TRUE.
///   - brickSize (SoSFInt32): edge of the empty-space bricks in voxels, in [4, 256]. Default 16.
///   - maxBrickMegabytes (SoSFFloat): largest single 3D texture in MiB (1 MiB = 2^20 bytes); larger
///     volumes are uploaded as bricks. In [0.01, 1048576] (outside: clamped with a warning; NaN
///     gives 512). Default 512.
///
/// Without a volume, without a LUT or with an empty LUT it draws nothing. Statistics of its GPU
/// work (uploads, bricks, bytes) are available through getStatistics().
///
/// File format / defaults:
/// \code
/// SoVolumeSlicer {
///   compositing ALPHA
///   textureMode TEXTURE_3D
///   numSlices 0
///   interacting FALSE
///   interactiveSlices 64
///   shading FALSE
///   skipEmptySpace TRUE
///   brickSize 16
///   maxBrickMegabytes 512
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/BrickGrid.h>
#include <ShapeTF/core/RenderStatistics.h>
#include <ShapeTF/core/Volume.h>

#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace shapetf::internal {
class SlicerContexts;
}

class SHAPETF_EXPORT SoVolumeSlicer : public SoNode {
  SO_NODE_HEADER(SoVolumeSlicer);

public:
  enum Compositing { ALPHA, MIP, AIP };
  enum TextureMode { TEXTURE_3D, TEXTURE_2D };

  static void initClass();
  SoVolumeSlicer();
  SoVolumeSlicer(const SoVolumeSlicer&) = delete;
  SoVolumeSlicer& operator=(const SoVolumeSlicer&) = delete;

  SoSFEnum compositing;
  SoSFEnum textureMode;
  SoSFInt32 numSlices;
  SoSFBool interacting;
  SoSFInt32 interactiveSlices;
  SoSFBool shading;
  SoSFBool skipEmptySpace;
  SoSFInt32 brickSize;
  SoSFFloat maxBrickMegabytes;

  /// Counters of the GPU work so far (summed over GL contexts) and of the last frame.
  const shapetf::RenderStatistics& getStatistics() const { return statistics_; }
  /// GL contexts that hold this node's textures and programs now (they are freed when Coin
  /// destroys a context).
  int getContextCount() const;

  void GLRender(SoGLRenderAction* action) override;
  void getBoundingBox(SoGetBoundingBoxAction* action) override;

protected:
  ~SoVolumeSlicer() override;

private:
  void updateBricks(const std::shared_ptr<const shapetf::Volume>& volume, std::uint64_t volumeRevision,
                    const std::shared_ptr<const shapetf::Classification>& table, std::uint64_t tableRevision);
  void warn(const std::string& message);
  void postFrameWarnings();

  std::unique_ptr<shapetf::internal::SlicerContexts> contexts_;
  shapetf::RenderStatistics statistics_;
  shapetf::BrickGrid grid_;
  std::weak_ptr<const shapetf::Volume> gridVolume_;
  std::uint64_t gridGeneration_ = 0;
  std::uint64_t gridRevision_ = 0;
  int gridBrickSize_ = 0;
  std::uint64_t visibleTableRevision_ = 0;
  const shapetf::Classification* visibleTable_ = nullptr;
  std::vector<char> visible_;
  std::string frameWarnings_;
  std::string lastWarning_;
};
