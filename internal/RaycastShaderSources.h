#pragma once
// The GLSL sources of SoVolumeRaycaster (internal/RaycastShaders.cpp compiles and links them): the
// viewport quad, the textured quad of the CPU image and the ray caster (CUBIC defined: cubic
// B-spline samples and gradients).

namespace shapetf::internal::raycastglsl {

extern const char* const kVersion;
extern const char* const kQuadVertex;
extern const char* const kImageFragment;
extern const char* const kRaycastFragment;

} // namespace shapetf::internal::raycastglsl
