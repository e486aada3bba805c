#include <ShapeTF/internal/RaycastShaders.h>

#include <ShapeTF/internal/RaycastShaderSources.h>

#include <vector>

namespace shapetf::internal {
namespace {
using namespace raycastglsl;

GLuint compile(GLenum type, const std::vector<const char*>& sources, std::string& error) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error += std::string("GLSL compile error (ray caster): ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

GLuint link(const std::vector<const char*>& vertex, const std::vector<const char*>& fragment, std::string& error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return 0;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error += std::string("GLSL link error (ray caster): ") + log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

void locate(RaycastProgram& p) {
  const GLuint g = p.program;
  auto at = [g](const char* name) { return glGetUniformLocation(g, name); };
  p.ndcToObject = at("ndcToObject");
  p.viewport = at("viewport");
  p.boxMin = at("boxMin");
  p.boxMax = at("boxMax");
  p.spacing = at("spacing");
  p.dims = at("dims");
  p.planeStep = at("planeStep");
  p.voxel = at("voxel");
  p.axis = at("axis");
  p.jitter = at("jitter");
  p.mode = at("mode");
  p.threshold = at("threshold");
  p.volume = at("volume");
  p.texelRange = at("texelRange");
  p.lut = at("lut");
  p.lutSize = at("lutSize");
  p.lutWidth = at("lutWidth");
  p.valueScale = at("valueScale");
  p.valueOffset = at("valueOffset");
  p.skip = at("skip");
  p.occupancy = at("occupancy");
  p.cellCounts = at("cellCounts");
  p.cellSize = at("cellSize");
  p.clipCount = at("clipCount");
  p.clip = at("clip");
  p.useDepth = at("useDepth");
  p.sceneDepth = at("sceneDepth");
  p.shading = at("shading");
  p.lighting = at("lighting");
  p.gradientThreshold = at("gradientThreshold");
  p.gradientScale = at("gradientScale");
  p.preIntegrated = at("preIntegrated");
  p.preTable = at("preTable");
  p.preSize = at("preSize");
  p.edgeSteps = at("edgeSteps");
  p.edgeSpan = at("edgeSpan");
  p.preMin = at("preMin");
  p.preScale = at("preScale");
}

} // namespace

bool RaycastShaders::build(std::string& error) {
  if (built()) return true;
  raycast.program = link({kQuadVertex}, {kVersion, kRaycastFragment}, error);
  image = link({kQuadVertex}, {kImageFragment}, error);
  if (!raycast.program || !image) {
    release();
    return false;
  }
  locate(raycast);
  imageTexture = glGetUniformLocation(image, "image");
  return true;
}

const RaycastProgram* RaycastShaders::cubic(std::string& error) {
  if (raycastCubic_.program) return &raycastCubic_;
  raycastCubic_.program = link({kQuadVertex}, {kVersion, "#define CUBIC 1\n", kRaycastFragment}, error);
  if (!raycastCubic_.program) return nullptr;
  locate(raycastCubic_);
  return &raycastCubic_;
}

void RaycastShaders::release() {
  if (raycast.program) glDeleteProgram(raycast.program);
  if (raycastCubic_.program) glDeleteProgram(raycastCubic_.program);
  if (image) glDeleteProgram(image);
  raycast = RaycastProgram{};
  raycastCubic_ = RaycastProgram{};
  image = 0;
}

} // namespace shapetf::internal
