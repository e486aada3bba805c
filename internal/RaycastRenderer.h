#pragma once
// SoVolumeRaycaster in one GL context: the CPU caster's image drawn as a textured viewport quad,
// or the GLSL ray caster over this context's volume, LUT, occupancy and depth textures. Every
// GL call of the ray-casting node is in internal/.

#include <ShapeTF/internal/GLHeaders.h>
#include <ShapeTF/internal/LutTexture.h>
#include <ShapeTF/internal/RaycastRequest.h>
#include <ShapeTF/internal/RaycastShaders.h>
#include <ShapeTF/internal/VolumeTextures.h>

#include <cstdint>
#include <string>
#include <vector>

namespace shapetf::internal {

class RaycastRenderer {
public:
  RaycastRenderer() = default;
  RaycastRenderer(const RaycastRenderer&) = delete;
  RaycastRenderer& operator=(const RaycastRenderer&) = delete;
  ~RaycastRenderer() = default;

  /// GL_RENDERER names a software rasterizer (llvmpipe, softpipe, swrast, "Software").
  static bool softwareRenderer();
  /// GL_RENDERER of the current context (empty when GL gives none).
  static std::string rendererName();

  /// The scene's depth in `viewport`, reduced by `factor` (1 or 2; the nearest of each block);
  /// empty when nothing has been drawn there (all at the far plane).
  std::vector<float> readDepth(const std::array<int, 4>& viewport, int factor);
  /// Draws a premultiplied RGBA image of width x height over the viewport (blended "over").
  bool drawImage(const std::vector<std::uint8_t>& rgba, int width, int height, std::string& error);
  /// The GLSL ray caster. False (nothing drawn) with a reason when this GL or this volume cannot
  /// take it (shaders, a volume over one 3D texture); the caller then renders on the CPU.
  bool renderGpu(const RaycastRequest& request, std::string& error);
  void release();

private:
  void drawQuad();
  void updateOccupancy(const RayCaster& caster);

  RaycastShaders shaders_;
  VolumeTextures textures_;
  LutTexture lut_;
  GLuint image_ = 0;
  int imageWidth_ = 0, imageHeight_ = 0;
  GLuint occupancy_ = 0;
  std::uint64_t occupancyGeneration_ = 0;
  const RayCaster* occupancyCaster_ = nullptr;
  GLuint depth_ = 0;
  // The caster's pre-integrated table as an RGBA32F size x size texture (front along s).
  GLuint preTable_ = 0;
  std::uint64_t preGeneration_ = 0;
  const RayCaster* preCaster_ = nullptr;
  std::vector<float> depthPixels_;
};

} // namespace shapetf::internal
