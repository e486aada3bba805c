#pragma once
// The GLSL functions that the ray caster (internal/RaycastShaderSources.cpp) and texture slicing
// (internal/SliceShaderSources.cpp) share, so that both renderers hash, classify, shade and take
// cubic samples with the very same code: each program puts kCommonFragment right after its
// #version line (and its #defines; CUBIC selects the cubic B-spline functions).

namespace shapetf::internal::commonglsl {

extern const char* const kCommonFragment;

} // namespace shapetf::internal::commonglsl
