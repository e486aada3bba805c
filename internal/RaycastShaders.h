#pragma once
// The GLSL programs of SoVolumeRaycaster: the GPU ray caster (one ray per pixel of a viewport
// quad, set up from the inverse model-view-projection exactly as core/RayCastView.h defines) and
// the textured quad that draws the CPU caster's image.

#include <ShapeTF/internal/GLHeaders.h>

#include <string>

namespace shapetf::internal {

struct RaycastProgram {
  GLuint program = 0;
  GLint ndcToObject = -1, viewport = -1, boxMin = -1, boxMax = -1, spacing = -1, dims = -1;
  GLint planeStep = -1, voxel = -1, axis = -1, jitter = -1, mode = -1, threshold = -1;
  GLint volume = -1, texelRange = -1, lut = -1, lutSize = -1, lutWidth = -1, valueScale = -1, valueOffset = -1;
  GLint skip = -1, occupancy = -1, cellCounts = -1, cellSize = -1;
  GLint clipCount = -1, clip = -1, useDepth = -1, sceneDepth = -1;
  GLint shading = -1, lighting = -1, gradientThreshold = -1, gradientScale = -1;
  GLint preIntegrated = -1, preTable = -1, preSize = -1, preMin = -1, preScale = -1;
  GLint edgeSteps = -1, edgeSpan = -1;
};

class RaycastShaders {
public:
  /// Compiles and links once (the context must be current); false with the GLSL log in `error`.
  bool build(std::string& error);
  void release();
  bool built() const { return raycast.program != 0 && image != 0; }
  /// The ray caster with cubic B-spline samples and gradients (built on first use, after
  /// build()); NULL with the GLSL log in `error`.
  const RaycastProgram* cubic(std::string& error);

  RaycastProgram raycast;
  GLuint image = 0;
  GLint imageTexture = -1;

private:
  RaycastProgram raycastCubic_;
};

} // namespace shapetf::internal
