#include <ShapeTF/internal/RaycastShaders.h>

#include <ShapeTF/internal/GlslProgram.h>
#include <ShapeTF/internal/RaycastShaderSources.h>
#include <ShapeTF/internal/ShaderCommonSources.h>

namespace shapetf::internal {
namespace {
using namespace raycastglsl;
using commonglsl::kCommonFragment;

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
  raycast.program = linkGlslProgram("ray caster", {kQuadVertex}, {kVersion, kCommonFragment, kRaycastFragment}, error);
  image = linkGlslProgram("ray caster image", {kQuadVertex}, {kImageFragment}, error);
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
  raycastCubic_.program =
      linkGlslProgram("cubic ray caster", {kQuadVertex}, {kVersion, "#define CUBIC 1\n", kCommonFragment, kRaycastFragment}, error);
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
