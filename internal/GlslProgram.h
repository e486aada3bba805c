#pragma once
// Compiling and linking a GLSL program, shared by the ray caster's and texture slicing's shader
// sets (internal/RaycastShaders.cpp, internal/SliceShaders.cpp), so that both report a broken
// shader the same way: which program, which stage, and the driver's info log.

#include <ShapeTF/internal/GLHeaders.h>

#include <string>
#include <vector>

namespace shapetf::internal {

/// Compiles the vertex and fragment stages from their source parts (concatenated in order, as
/// glShaderSource does) and links them, in the current context. Returns the program, or 0 with
/// "GLSL compile error (<program>, <stage> shader): <log>" or "GLSL link error (<program>): <log>"
/// appended to `error` (on a line of its own after earlier text, so that several failures of one
/// build read apart); `program` names it for the user (e.g. "ray caster", "3D slices"). No shader
/// object is left behind.
GLuint linkGlslProgram(const std::string& program, const std::vector<const char*>& vertex,
                       const std::vector<const char*>& fragment, std::string& error);

} // namespace shapetf::internal
