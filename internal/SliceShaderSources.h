#pragma once
// The GLSL sources of texture slicing (internal/SliceShaders.cpp compiles and links them):
// the slice vertex shader, the fragment parts (classification and compositing common to both
// paths, the sampling of each path, the 2D path's fast slabs) and the compositing pass.

namespace shapetf::internal::sliceglsl {

extern const char* const kVersion;
extern const char* const kSliceVertex;
extern const char* const kSliceFragmentCommon;
extern const char* const kSample3D;
extern const char* const kSample3DCubic;
extern const char* const kSample2D;
extern const char* const kFastSlab2D;
extern const char* const kCompositeVertex;
extern const char* const kCompositeFragment;

} // namespace shapetf::internal::sliceglsl
