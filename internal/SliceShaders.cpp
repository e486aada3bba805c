#include <ShapeTF/internal/SliceShaders.h>

#include <ShapeTF/internal/GlslProgram.h>
#include <ShapeTF/internal/ShaderCommonSources.h>
#include <ShapeTF/internal/SliceShaderSources.h>

#include <string>

namespace shapetf::internal {
namespace {
using namespace sliceglsl;
using commonglsl::kCommonFragment;

void locate(SliceProgram& p) {
  const GLuint g = p.program;
  p.tcScale = glGetUniformLocation(g, "tcScale");
  p.tcOffset = glGetUniformLocation(g, "tcOffset");
  p.volume = glGetUniformLocation(g, "volume");
  p.slice0 = glGetUniformLocation(g, "slice0");
  p.slice1 = glGetUniformLocation(g, "slice1");
  p.slice2 = glGetUniformLocation(g, "slice2");
  p.slice3 = glGetUniformLocation(g, "slice3");
  p.sliceWeight = glGetUniformLocation(g, "sliceWeight");
  p.planeU = glGetUniformLocation(g, "planeU");
  p.planeV = glGetUniformLocation(g, "planeV");
  p.lut = glGetUniformLocation(g, "lut");
  p.lutSize = glGetUniformLocation(g, "lutSize");
  p.lutWidth = glGetUniformLocation(g, "lutWidth");
  p.valueScale = glGetUniformLocation(g, "valueScale");
  p.valueOffset = glGetUniformLocation(g, "valueOffset");
  p.mode = glGetUniformLocation(g, "mode");
  p.aipWeight = glGetUniformLocation(g, "aipWeight");
  p.preIntegrated = glGetUniformLocation(g, "preIntegrated");
  p.preTable = glGetUniformLocation(g, "preTable");
  p.subSlabs = glGetUniformLocation(g, "subSlabs");
  p.boxMin = glGetUniformLocation(g, "boxMin");
  p.boxMax = glGetUniformLocation(g, "boxMax");
  p.stackAxis = glGetUniformLocation(g, "stackAxis");
  p.layerCount = glGetUniformLocation(g, "layerCount");
  p.layerBase = glGetUniformLocation(g, "layerBase");
  p.layerStride = glGetUniformLocation(g, "layerStride");
  p.preGrid = glGetUniformLocation(g, "preGrid");
  p.preSize = glGetUniformLocation(g, "preSize");
  p.perspective = glGetUniformLocation(g, "perspective");
  p.eye = glGetUniformLocation(g, "eye");
  p.viewDirection = glGetUniformLocation(g, "viewDirection");
  p.planeNormal = glGetUniformLocation(g, "planeNormal");
  p.planeSpacing = glGetUniformLocation(g, "planeSpacing");
  p.referenceThickness = glGetUniformLocation(g, "referenceThickness");
  p.clipCount = glGetUniformLocation(g, "clipCount");
  p.clipPlanes = glGetUniformLocation(g, "clipPlanes");
  p.shading = glGetUniformLocation(g, "shading");
  p.voxelStep = glGetUniformLocation(g, "voxelStep");
  p.gradientScale = glGetUniformLocation(g, "gradientScale");
  p.lighting = glGetUniformLocation(g, "lighting");
  p.gradientThreshold = glGetUniformLocation(g, "gradientThreshold");
  p.twoD = glGetUniformLocation(g, "twoD");
  p.lut2D = glGetUniformLocation(g, "lut2D");
  p.lut2DEntries = glGetUniformLocation(g, "lut2DEntries");
  p.lut2DRows = glGetUniformLocation(g, "lut2DRows");
  p.gradientMap = glGetUniformLocation(g, "gradientMap");
  p.gradientVolume = glGetUniformLocation(g, "gradientVolume");
  p.jitter = glGetUniformLocation(g, "jitter");
}

} // namespace

bool SliceShaders::build(std::string& error) {
  if (built()) return true;
  slices3D.program = linkGlslProgram("3D slices", {kSliceVertex}, {kVersion, kCommonFragment, kSample3D, kSliceFragmentCommon}, error);
  slices2D.program = linkGlslProgram("2D slices", {kSliceVertex}, {kVersion, kCommonFragment, kSample2D, kSliceFragmentCommon}, error);
  composite = linkGlslProgram("slice compositing", {kCompositeVertex}, {kCompositeFragment}, error);
  if (!slices3D.program || !slices2D.program || !composite) {
    release();
    return false;
  }
  locate(slices3D);
  locate(slices2D);
  compositeTexture = glGetUniformLocation(composite, "accumulated");
  return true;
}

const SliceProgram* SliceShaders::cubic3D(std::string& error) {
  if (slices3DCubic_.program) return &slices3DCubic_;
  slices3DCubic_.program = linkGlslProgram("cubic 3D slices", {kSliceVertex},
                                           {kVersion, "#define CUBIC 1\n", kCommonFragment, kSample3DCubic, kSliceFragmentCommon}, error);
  if (!slices3DCubic_.program) return nullptr;
  locate(slices3DCubic_);
  return &slices3DCubic_;
}

const SliceProgram* SliceShaders::fast2D(int samples, std::string& error) {
  if (samples < 2 || samples > kMaxFastSamples) return nullptr;
  SliceProgram& p = fast2D_[static_cast<std::size_t>(samples - 2)];
  if (p.program) return &p;
  const std::string define = "#define FAST_SAMPLES " + std::to_string(samples) + "\n";
  p.program = linkGlslProgram("fast 2D slabs", {kSliceVertex},
                              {kVersion, define.c_str(), kCommonFragment, kSample2D, kFastSlab2D, kSliceFragmentCommon}, error);
  if (!p.program) return nullptr;
  locate(p);
  const char* names[] = {"front0", "back0", "front1", "back1", "front2", "back2", "front3", "back3"};
  glUseProgram(p.program);
  for (int i = 0; i < 8; ++i) glUniform1i(glGetUniformLocation(p.program, names[i]), kFastFirstUnit + i);
  p.pairWeight = glGetUniformLocation(p.program, "pairWeight");
  return &p;
}

void SliceShaders::release() {
  for (GLuint* p : {&slices3D.program, &slices2D.program, &composite}) {
    if (*p) glDeleteProgram(*p);
    *p = 0;
  }
  if (slices3DCubic_.program) glDeleteProgram(slices3DCubic_.program);
  slices3DCubic_.program = 0;
  for (SliceProgram& f : fast2D_) {
    if (f.program) glDeleteProgram(f.program);
    f.program = 0;
  }
}

} // namespace shapetf::internal
