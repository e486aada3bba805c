#include <ShapeTF/internal/RaycastRenderer.h>

#include <ShapeTF/core/SliceGeometry.h>

#include <algorithm>
#include <cstring>

namespace shapetf::internal {
namespace {

// GL state that the quads must not inherit from the scene (Coin restores the rest lazily from
// its elements; the attributes are pushed and popped around every draw).
void neutralState() {
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_LIGHTING);
  glDisable(GL_CULL_FACE);
  glDisable(GL_ALPHA_TEST);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_TEXTURE_3D);
  GLint planes = 0;
  glGetIntegerv(GL_MAX_CLIP_PLANES, &planes);
  // Clip planes act in the ray set-up (object space): the quad itself must not be clipped.
  for (GLint i = 0; i < planes; ++i) glDisable(static_cast<GLenum>(GL_CLIP_PLANE0 + i));
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void texture2D(GLuint& name, GLint filter) {
  if (!name) glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
}

} // namespace

std::string RaycastRenderer::rendererName() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? std::string(name) : std::string();
}

bool RaycastRenderer::softwareRenderer() {
  std::string s = rendererName();
  if (s.empty()) return true;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* soft : {"llvmpipe", "softpipe", "swrast", "software", "swiftshader", "lavapipe"})
    if (s.find(soft) != std::string::npos) return true;
  return false;
}

std::vector<float> RaycastRenderer::readDepth(const std::array<int, 4>& vp, int factor) {
  const int w = vp[2], h = vp[3];
  depthPixels_.resize(static_cast<std::size_t>(std::max(0, w)) * static_cast<std::size_t>(std::max(0, h)));
  if (depthPixels_.empty()) return {};
  glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(vp[0], vp[1], w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depthPixels_.data());
  glPopClientAttrib();
  if (std::all_of(depthPixels_.begin(), depthPixels_.end(), [](float z) { return z >= 1.0f; })) return {};
  if (factor <= 1) return depthPixels_;
  const int rw = (w + factor - 1) / factor, rh = (h + factor - 1) / factor;
  std::vector<float> reduced(static_cast<std::size_t>(rw) * static_cast<std::size_t>(rh), 1.0f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float& r = reduced[static_cast<std::size_t>(y / factor) * static_cast<std::size_t>(rw) + static_cast<std::size_t>(x / factor)];
      r = std::min(r, depthPixels_[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)]);
    }
  return reduced;
}

void RaycastRenderer::drawQuad() {
  glBegin(GL_TRIANGLE_STRIP);
  glVertex2f(-1.0f, -1.0f);
  glVertex2f(1.0f, -1.0f);
  glVertex2f(-1.0f, 1.0f);
  glVertex2f(1.0f, 1.0f);
  glEnd();
}

bool RaycastRenderer::drawImage(const std::vector<std::uint8_t>& rgba, int width, int height, std::string& error) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4) return true;
  if (!shaders_.build(error)) return false;
  GLint previousProgram = 0, previousUnit = GL_TEXTURE0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previousProgram);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &previousUnit);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  glActiveTexture(GL_TEXTURE0);
  // Half-resolution images are magnified: linear filtering is the upsampling.
  texture2D(image_, GL_LINEAR);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  if (width != imageWidth_ || height != imageHeight_) {
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    imageWidth_ = width;
    imageHeight_ = height;
  } else {
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  }
  neutralState();
  glUseProgram(shaders_.image);
  glUniform1i(shaders_.imageTexture, 0);
  drawQuad();
  glBindTexture(GL_TEXTURE_2D, 0);
  glPopClientAttrib();
  glPopAttrib();
  glUseProgram(static_cast<GLuint>(previousProgram));
  glActiveTexture(static_cast<GLenum>(previousUnit));
  return true;
}

void RaycastRenderer::updateOccupancy(const RayCaster& caster) {
  if (occupancy_ && occupancyCaster_ == &caster && occupancyGeneration_ == caster.occupancyGeneration()) return;
  const auto counts = caster.cells().counts();
  // The chessboard distance to the nearest visible cell, 0 = visible (the shader leaps as the
  // CPU caster does).
  const std::vector<std::uint8_t>& texels = caster.cellDistance();
  if (!occupancy_) glGenTextures(1, &occupancy_);
  glBindTexture(GL_TEXTURE_3D, occupancy_);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, counts[0], counts[1], counts[2], 0, GL_RED, GL_UNSIGNED_BYTE, texels.data());
  occupancyCaster_ = &caster;
  occupancyGeneration_ = caster.occupancyGeneration();
}

bool RaycastRenderer::renderGpu(const RaycastRequest& r, std::string& error) {
  if (!r.volume || r.volume->empty() || !r.table || r.table->empty() || !r.caster) return true;
  if (!shaders_.build(error)) return false;
  const Volume& v = *r.volume;
  const auto& view = r.view;
  if (view.width != r.viewport[2] || view.height != r.viewport[3]) {
    error = "the GPU ray caster renders at full resolution only";
    return false;
  }
  if (r.caster->occupancy().empty()) return true; // the table is empty: nothing to draw
  GLint previousProgram = 0, previousUnit = GL_TEXTURE0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previousProgram);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &previousUnit);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  bool ok = true;
  if (!textures_.holds(r.volume, r.volumeRevision, TexturePath::Texture3D, r.maxTextureBytes, 1))
    textures_.upload(r.volume, r.volumeRevision, TexturePath::Texture3D, r.maxTextureBytes, 1, r.statistics);
  if (textures_.bricks().size() != 1) {
    error = "the volume needs " + std::to_string(textures_.bricks().size()) +
            " 3D textures (over GL_MAX_3D_TEXTURE_SIZE or the brick limit); the GPU ray caster takes one";
    ok = false;
  }
  const RaycastProgram* program = &shaders_.raycast;
  if (ok && r.parameters.interpolation == Interpolation::Cubic) {
    program = shaders_.cubic(error);
    ok = program != nullptr;
  }
  if (ok) {
    glActiveTexture(GL_TEXTURE1);
    lut_.update(*r.table, r.tableRevision, r.statistics);
    glActiveTexture(GL_TEXTURE2);
    updateOccupancy(*r.caster);
    const RayCastParameters& q0 = r.parameters;
    const bool pre = q0.mode == CompositingMode::Alpha && q0.classification == ClassificationMode::PreIntegrated;
    const PreIntegratedTable* table = pre ? &r.caster->preIntegratedTable(q0.preIntegrationQuality) : nullptr;
    if (table && table->empty()) table = nullptr;
    if (table) {
      glActiveTexture(GL_TEXTURE4);
      const std::uint64_t generation = r.caster->statistics().preIntegrations;
      if (!preTable_ || preCaster_ != r.caster || preGeneration_ != generation) {
        texture2D(preTable_, GL_NEAREST);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, table->size(), table->size(), 0, GL_RGBA, GL_FLOAT, table->grid().data());
        preCaster_ = r.caster;
        preGeneration_ = generation;
        if (r.statistics) {
          ++r.statistics->preIntegrationUploads;
          r.statistics->preIntegrationSize = table->size();
        }
      }
    }
    const bool useDepth = !view.depth.empty();
    if (useDepth) {
      glActiveTexture(GL_TEXTURE3);
      texture2D(depth_, GL_NEAREST);
      glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
      glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, view.width, view.height, 0, GL_RED, GL_FLOAT, view.depth.data());
    }
    neutralState();
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, textures_.bricks()[0].texture);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, lut_.texture());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_3D, occupancy_);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, table ? preTable_ : 0);
    const RaycastProgram& p = *program;
    glUseProgram(p.program);
    glUniformMatrix4fv(p.ndcToObject, 1, GL_FALSE, &view.ndcToObject[0][0]);
    glUniform4f(p.viewport, static_cast<float>(r.viewport[0]), static_cast<float>(r.viewport[1]),
                static_cast<float>(r.viewport[2]), static_cast<float>(r.viewport[3]));
    const Box box = volumeBox(v);
    glUniform3f(p.boxMin, box.min.x, box.min.y, box.min.z);
    glUniform3f(p.boxMax, box.max.x, box.max.y, box.max.z);
    glUniform3f(p.spacing, v.spacing[0], v.spacing[1], v.spacing[2]);
    glUniform3f(p.dims, static_cast<float>(v.dims[0]), static_cast<float>(v.dims[1]), static_cast<float>(v.dims[2]));
    const RayCastParameters& q = r.parameters;
    const float voxel = std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2]));
    glUniform1f(p.planeStep, q.sampleDistance * voxel);
    glUniform1f(p.voxel, voxel);
    const Vec3 axis = viewAxis(view);
    glUniform3f(p.axis, axis.x, axis.y, axis.z);
    glUniform1i(p.jitter, q.jitter ? 1 : 0);
    glUniform1i(p.mode, q.mode == CompositingMode::Alpha ? 0 : (q.mode == CompositingMode::Mip ? 1 : 2));
    glUniform1f(p.threshold, q.terminationThreshold);
    glUniform1i(p.volume, 0);
    glUniform1f(p.texelRange, textures_.texelRange());
    glUniform1i(p.lut, 1);
    glUniform1i(p.lutSize, lut_.size());
    glUniform1i(p.lutWidth, LutTexture::kWidth);
    const LutIndexMap map = lutIndexMap(*r.table, v);
    glUniform1f(p.valueScale, static_cast<float>(map.scale));
    glUniform1f(p.valueOffset, static_cast<float>(map.offset));
    glUniform1i(p.skip, q.skipEmptySpace ? 1 : 0);
    glUniform1i(p.occupancy, 2);
    const auto counts = r.caster->cells().counts();
    glUniform3i(p.cellCounts, counts[0], counts[1], counts[2]);
    glUniform1f(p.cellSize, static_cast<float>(r.caster->cellSize()));
    const int clips = static_cast<int>(std::min<std::size_t>(view.clipPlanes.size(), 6));
    glUniform1i(p.clipCount, clips);
    if (clips > 0) glUniform4fv(p.clip, clips, &view.clipPlanes[0].a);
    glUniform1i(p.useDepth, useDepth ? 1 : 0);
    glUniform1i(p.sceneDepth, 3);
    glUniform1i(p.shading, q.mode == CompositingMode::Alpha && q.shading.enabled ? 1 : 0);
    glUniform4f(p.lighting, q.shading.ambient, q.shading.diffuse, q.shading.specular, q.shading.shininess);
    glUniform1f(p.gradientThreshold, q.shading.gradientThreshold);
    glUniform3f(p.gradientScale, 1.0f / (2.0f * 65535.0f * v.spacing[0]), 1.0f / (2.0f * 65535.0f * v.spacing[1]),
                1.0f / (2.0f * 65535.0f * v.spacing[2]));
    glUniform1i(p.preIntegrated, table ? 1 : 0);
    glUniform1i(p.preTable, 4);
    glUniform1i(p.preSize, table ? table->size() : 2);
    const EdgeRefinement edges = edgeRefinementSteps(q, lut_.size());
    glUniform1i(p.edgeSteps, edges.steps);
    glUniform1f(p.edgeSpan, edges.span);
    glUniform1f(p.preMin, table ? static_cast<float>(table->positionMin()) : 0.0f);
    glUniform1f(p.preScale, table ? static_cast<float>((table->size() - 1) / (table->positionMax() - table->positionMin())) : 0.0f);
    drawQuad();
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, 0);
    for (GLenum unit : {GL_TEXTURE2, GL_TEXTURE0}) {
      glActiveTexture(unit);
      glBindTexture(GL_TEXTURE_3D, 0);
    }
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE3);
    glBindTexture(GL_TEXTURE_2D, 0);
    if (r.statistics) ++r.statistics->frames;
  }
  glPopClientAttrib();
  glPopAttrib();
  glUseProgram(static_cast<GLuint>(previousProgram));
  glActiveTexture(static_cast<GLenum>(previousUnit));
  return ok;
}

void RaycastRenderer::release() {
  shaders_.release();
  textures_.release();
  lut_.release();
  for (GLuint* t : {&image_, &occupancy_, &depth_, &preTable_}) {
    if (*t) glDeleteTextures(1, t);
    *t = 0;
  }
  imageWidth_ = imageHeight_ = 0;
  occupancyCaster_ = nullptr;
  preCaster_ = nullptr;
}

} // namespace shapetf::internal
