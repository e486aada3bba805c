#pragma once
// Texture slicing in one GL context: owns that context's programs, volume and LUT textures and
// accumulation buffer, and draws one frame of an SliceRequest. Every GL call of the volume
// renderer is in internal/; nothing here knows the node.

#include <ShapeTF/internal/AccumulationBuffer.h>
#include <ShapeTF/internal/GLHeaders.h>
#include <ShapeTF/internal/LutTexture.h>
#include <ShapeTF/internal/PreIntegratedTexture.h>
#include <ShapeTF/internal/SliceRequest.h>
#include <ShapeTF/internal/SliceShaders.h>
#include <ShapeTF/internal/VolumeTextures.h>

#include <ShapeTF/core/SliceGeometry.h>

#include <cstdint>
#include <string>
#include <vector>

namespace shapetf::internal {

class SliceRenderer {
public:

  SliceRenderer() = default;
  SliceRenderer(const SliceRenderer&) = delete;
  SliceRenderer& operator=(const SliceRenderer&) = delete;
  ~SliceRenderer() = default;

  /// Draws the request into the current frame buffer (the context must be current). Draws
  /// nothing for a request without volume, table or slices. Returns false with a message when the
  /// GL cannot do it (shader or frame buffer failure); the GL state is restored either way.
  bool render(const SliceRequest& request, std::string& error);
  /// Deletes every GL object (the context must be current).
  void release();

private:
  // A box drawn with one texture brick: an empty-space brick, or the whole brick region.
  struct DrawBox {
    Box box;
    int brick = -1; // index into the request's BrickGrid, -1: always drawn
  };

  static bool preIntegrating(const SliceRequest& request);
  void updateDrawBoxes(const SliceRequest& request);
  void setCommonUniforms(const SliceProgram& p, const SliceRequest& request, const SlicePlanes& planes);
  void draw3D(const SliceRequest& request, const SlicePlanes& planes, const SliceProgram& program);
  void draw2D(const SliceRequest& request, const SlicePlanes& planes);
  // Appends the triangles of plane d through the visible boxes of `boxes`; with `inner`, the
  // parts inside it (laterally, for the 2D path's axis-aligned planes) to innerVertices instead.
  void appendPlane(const std::vector<DrawBox>& boxes, const SliceRequest& request, Vec3 n, float d,
                   const Box* inner = nullptr, std::vector<float>* innerVertices = nullptr);
  static void appendPolygon(const Box& b, Vec3 n, float d, std::vector<float>& out);
  void countBricks(const SliceRequest& request);
  void updateMargin(const SliceRequest& request, const SlicePlanes& planes);
  // Uploads what 2D classification needs (gradient texture, 2D table) and decides whether this
  // frame classifies in 2D; a reason it cannot goes to `notice`. In SliceRenderer2D.cpp.
  bool prepare2D(const SliceRequest& request, std::string& notice);
  void setUniforms2D(const SliceProgram& p, const SliceRequest& request);

  SliceShaders shaders_;
  VolumeTextures textures_;
  LutTexture lut_;
  // 2D classification: the gradient magnitude on the value texture's bricks, the 2D table.
  VolumeTextures gradientTextures_;
  LutTexture lut2D_;
  std::uint64_t lut2DRevision_ = 0;
  bool twoD_ = false;
  PreIntegratedTexture preIntegrated_;
  AccumulationBuffer accumulation_;
  // drawBoxes_[t]: the boxes drawn with texture brick t (a single list on the 2D path).
  std::vector<std::vector<DrawBox>> drawBoxes_;
  const BrickGrid* drawBoxesGrid_ = nullptr;
  std::uint64_t drawBoxesRevision_ = 0;
  std::uint64_t drawBoxesGeneration_ = 0;
  std::size_t drawBoxesBricks_ = 0;
  bool drawBoxesValid_ = false;
  std::vector<float> vertices_;
  std::vector<float> innerVertices_;
  // This frame's volume box and how far its surface faces grow (pre-integrated slabs).
  Box volumeBox_;
  float margin_ = 0.0f;
  // Every ray through the box goes along +normal (the 2D path's fast slabs rely on it).
  bool raysAlongNormal_ = false;
};

} // namespace shapetf::internal
