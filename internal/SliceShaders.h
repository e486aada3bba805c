#pragma once
// The GLSL programs of texture slicing: one for 3D-texture slices, one for 2D multi-texture
// slices, one that composites the accumulation buffer over the frame. Built per GL context.

#include <ShapeTF/internal/GLHeaders.h>

#include <array>
#include <string>

namespace shapetf::internal {

struct SliceProgram {
  GLuint program = 0;
  GLint tcScale = -1, tcOffset = -1;
  GLint volume = -1, slice0 = -1, slice1 = -1, slice2 = -1, slice3 = -1, sliceWeight = -1;
  GLint stackAxis = -1, layerCount = -1, layerBase = -1, layerStride = -1;
  GLint planeU = -1, planeV = -1;
  GLint lut = -1, lutSize = -1, lutWidth = -1, valueScale = -1, valueOffset = -1;
  GLint mode = -1, aipWeight = -1;
  GLint preIntegrated = -1, subSlabs = -1, boxMin = -1, boxMax = -1, preTable = -1, preGrid = -1, preSize = -1;
  GLint perspective = -1, eye = -1, viewDirection = -1, planeNormal = -1, planeSpacing = -1, referenceThickness = -1;
  GLint clipCount = -1, clipPlanes = -1;
  GLint shading = -1, voxelStep = -1, gradientScale = -1, lighting = -1, gradientThreshold = -1;
  GLint twoD = -1, lut2D = -1, lut2DEntries = -1, lut2DRows = -1, gradientMap = -1, gradientVolume = -1;
  GLint jitter = -1, pairWeight = -1;
};

class SliceShaders {
public:
  SliceShaders() = default;
  SliceShaders(const SliceShaders&) = delete;
  SliceShaders& operator=(const SliceShaders&) = delete;
  ~SliceShaders() = default;

  /// Compiles and links the programs in the current context; false with the GLSL log in `error`.
  bool build(std::string& error);
  /// Deletes the programs (the owning context must be current).
  void release();
  bool built() const { return slices3D.program != 0; }
  /// The 2D path's program for pre-integrated slabs that stay inside the box, `samples` samples
  /// each (2..kMaxFastSamples; NULL otherwise or on a GLSL error), built on first use. Its layer
  /// samplers read units kFastFirstUnit..+7.
  const SliceProgram* fast2D(int samples, std::string& error);
  /// The 3D path's program with cubic B-spline samples and gradients (core/CubicSampling.h),
  /// built on first use; NULL with the GLSL log in `error`.
  const SliceProgram* cubic3D(std::string& error);
  static constexpr int kMaxFastSamples = 4;
  static constexpr int kFastFirstUnit = 8;

  SliceProgram slices3D;
  SliceProgram slices2D;
  GLuint composite = 0;
  GLint compositeTexture = -1;

private:
  SliceProgram fast2D_[kMaxFastSamples - 1];
  SliceProgram slices3DCubic_;
};

} // namespace shapetf::internal
