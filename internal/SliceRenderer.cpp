#include <ShapeTF/internal/SliceRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace shapetf::internal {
namespace {

float minSpacing(const Volume& v) { return std::min(v.spacing[0], std::min(v.spacing[1], v.spacing[2])); }

// The part of the volume box covering voxels [lo, hi), with the far faces taken from the box
// itself, as BrickGrid computes its boxes (so the values agree bit for bit).
Box regionBox(const Volume& v, const Box& box, const std::array<int, 3>& lo, const std::array<int, 3>& hi) {
  Box b;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    b.min[a] = box.min[a] + static_cast<float>(lo[ua]) * v.spacing[ua];
    b.max[a] = hi[ua] == v.dims[ua] ? box.max[a] : box.min[a] + static_cast<float>(hi[ua]) * v.spacing[ua];
  }
  return b;
}

bool inside(const std::array<int, 3>& p, const std::array<int, 3>& lo, const std::array<int, 3>& hi) {
  return p[0] >= lo[0] && p[0] < hi[0] && p[1] >= lo[1] && p[1] < hi[1] && p[2] >= lo[2] && p[2] < hi[2];
}

} // namespace

void SliceRenderer::updateDrawBoxes(const SliceRequest& request) {
  const std::size_t brickCount = request.path == TexturePath::Texture3D ? textures_.bricks().size() : 1;
  if (drawBoxesValid_ && drawBoxesGrid_ == request.bricks && drawBoxesRevision_ == request.volumeRevision &&
      drawBoxesGeneration_ == request.bricksGeneration && drawBoxesBricks_ == brickCount &&
      drawBoxes_.size() == brickCount)
    return;
  const Volume& v = *request.volume;
  const Box box = volumeBox(v);
  drawBoxes_.assign(brickCount, {});
  for (std::size_t t = 0; t < brickCount; ++t) {
    std::array<int, 3> lo{{0, 0, 0}};
    std::array<int, 3> hi = v.dims;
    if (request.path == TexturePath::Texture3D) {
      lo = textures_.bricks()[t].layout.lo;
      hi = textures_.bricks()[t].layout.hi;
    }
    if (!request.bricks) {
      drawBoxes_[t].push_back({regionBox(v, box, lo, hi), -1});
      continue;
    }
    const auto& bricks = request.bricks->bricks();
    for (std::size_t b = 0; b < bricks.size(); ++b) {
      if (inside(bricks[b].lo, lo, hi)) drawBoxes_[t].push_back({bricks[b].box, static_cast<int>(b)});
    }
  }
  drawBoxesGrid_ = request.bricks;
  drawBoxesRevision_ = request.volumeRevision;
  drawBoxesGeneration_ = request.bricksGeneration;
  drawBoxesBricks_ = brickCount;
  drawBoxesValid_ = true;
}

void SliceRenderer::appendPlane(const std::vector<DrawBox>& boxes, const SliceRequest& request, Vec3 n, float d,
                                const Box* inner, std::vector<float>* innerVertices) {
  for (const DrawBox& db : boxes) {
    if (db.brick >= 0 && request.visible && !(*request.visible)[static_cast<std::size_t>(db.brick)]) continue;
    // Faces on the volume's surface grow by the margin (slabs reaching into the volume from a
    // plane just outside it); the shader clips every slab to the volume box.
    Box b = db.box;
    for (int a = 0; a < 3; ++a) {
      if (b.min[a] == volumeBox_.min[a]) b.min[a] -= margin_;
      if (b.max[a] == volumeBox_.max[a]) b.max[a] += margin_;
    }
    // Most planes miss most bricks: reject by the box's extent along n before cutting.
    const Vec3 h = b.size() * 0.5f;
    const float reach = std::fabs(n.x) * h.x + std::fabs(n.y) * h.y + std::fabs(n.z) * h.z;
    if (std::fabs(dot(n, b.center()) - d) > reach) continue;
    if (!inner) {
      appendPolygon(b, n, d, vertices_);
      continue;
    }
    // b cut by the planes of `inner`'s faces into up to 27 boxes: the middle one goes to
    // innerVertices, the rest to vertices_; cut along box coordinates, so that the pieces share
    // bit-identical edges.
    std::array<float, 4> cut[3];
    for (int a = 0; a < 3; ++a)
      cut[a] = {b.min[a], std::clamp(inner->min[a], b.min[a], b.max[a]), std::clamp(inner->max[a], b.min[a], b.max[a]), b.max[a]};
    for (int i = 0; i < 27; ++i) {
      const int c[3] = {i % 3, i / 3 % 3, i / 9};
      Box q;
      for (int a = 0; a < 3; ++a) {
        q.min[a] = cut[a][static_cast<std::size_t>(c[a])];
        q.max[a] = cut[a][static_cast<std::size_t>(c[a]) + 1];
      }
      if (!(q.min.x < q.max.x && q.min.y < q.max.y && q.min.z < q.max.z)) continue;
      const Vec3 h = q.size() * 0.5f;
      if (std::fabs(dot(n, q.center()) - d) > std::fabs(n.x) * h.x + std::fabs(n.y) * h.y + std::fabs(n.z) * h.z) continue;
      appendPolygon(q, n, d, i == 13 ? *innerVertices : vertices_);
    }
  }
}

void SliceRenderer::appendPolygon(const Box& b, Vec3 n, float d, std::vector<float>& out) {
  std::array<Vec3, 6> poly;
  const int count = slicePolygon(b, n, d, poly);
  for (int i = 1; i + 1 < count; ++i) {
    for (const Vec3& p : {poly[0], poly[static_cast<std::size_t>(i)], poly[static_cast<std::size_t>(i) + 1]}) {
      out.push_back(p.x);
      out.push_back(p.y);
      out.push_back(p.z);
    }
  }
}

void SliceRenderer::updateMargin(const SliceRequest& request, const SlicePlanes& planes) {
  volumeBox_ = volumeBox(*request.volume);
  margin_ = 0.0f;
  raysAlongNormal_ = false;
  if (!preIntegrating(request)) return;
  // A slab reaches half its length along its ray from the fragment: planes.spacing / (2 cos),
  // cos the smallest over the rays through the box (the box corners for a perspective camera);
  // a jittered one up to its whole length.
  const float toward = dot(planes.normal, normalize(request.viewDirection));
  float cosine = std::fabs(toward);
  raysAlongNormal_ = toward > 0.0f;
  if (request.perspective) {
    for (int i = 0; i < 8; ++i) {
      const float c = dot(planes.normal, normalize(volumeBox_.corner(i) - request.eye));
      cosine = std::min(cosine, std::fabs(c));
      raysAlongNormal_ = raysAlongNormal_ && c > 0.0f;
    }
  }
  margin_ = (request.jitter ? 1.0f : 0.5f) * planes.spacing / std::max(cosine, 0.05f);
}

void SliceRenderer::countBricks(const SliceRequest& request) {
  if (!request.statistics) return;
  int drawn = 0, skipped = 0;
  for (const auto& list : drawBoxes_) {
    for (const DrawBox& b : list) {
      const bool visible = b.brick < 0 || !request.visible || (*request.visible)[static_cast<std::size_t>(b.brick)];
      (visible ? drawn : skipped) += 1;
    }
  }
  request.statistics->bricksDrawn = drawn;
  request.statistics->bricksSkipped = skipped;
}

bool SliceRenderer::preIntegrating(const SliceRequest& request) {
  return request.mode == CompositingMode::Alpha && request.classification == ClassificationMode::PreIntegrated &&
         request.preIntegrated && !request.preIntegrated->empty();
}

void SliceRenderer::setCommonUniforms(const SliceProgram& p, const SliceRequest& request, const SlicePlanes& planes) {
  const Volume& v = *request.volume;
  const Vec3 dir = normalize(request.viewDirection);
  const LutIndexMap map = lutIndexMap(*request.table, v);
  glUniform1i(p.lut, 1);
  glUniform1i(p.lutSize, lut_.size());
  glUniform1i(p.lutWidth, LutTexture::kWidth);
  glUniform1f(p.valueScale, static_cast<float>(map.scale * textures_.texelRange()));
  glUniform1f(p.valueOffset, static_cast<float>(map.offset));
  glUniform1i(p.mode, request.mode == CompositingMode::Alpha ? 0 : (request.mode == CompositingMode::Mip ? 1 : 2));
  glUniform1f(p.aipWeight, 1.0f / static_cast<float>(planes.distances.size()));
  const bool pre = preIntegrating(request);
  glUniform1i(p.preIntegrated, pre ? 1 : 0);
  glUniform1i(p.preTable, 7);
  glUniform1i(p.subSlabs, std::clamp(request.subSlabs, 1, kMaxSubSlabs));
  glUniform3f(p.boxMin, volumeBox_.min.x, volumeBox_.min.y, volumeBox_.min.z);
  glUniform3f(p.boxMax, volumeBox_.max.x, volumeBox_.max.y, volumeBox_.max.z);
  if (pre) {
    const PreIntegratedTable& t = *request.preIntegrated;
    const double scale = (t.size() - 1) / (t.positionMax() - t.positionMin());
    glUniform2f(p.preGrid, static_cast<float>(scale), static_cast<float>(-t.positionMin() * scale));
    glUniform1f(p.preSize, static_cast<float>(t.size()));
  }
  glUniform1i(p.perspective, request.perspective ? 1 : 0);
  glUniform3f(p.eye, request.eye.x, request.eye.y, request.eye.z);
  glUniform3f(p.viewDirection, dir.x, dir.y, dir.z);
  glUniform3f(p.planeNormal, planes.normal.x, planes.normal.y, planes.normal.z);
  glUniform1f(p.planeSpacing, planes.spacing);
  glUniform1f(p.referenceThickness, request.referenceThickness > 0.0f ? request.referenceThickness : minSpacing(v));
  const int clips = std::min<int>(static_cast<int>(request.clipPlanes.size()), kMaxClipPlanes);
  std::array<float, 4 * kMaxClipPlanes> clip{};
  for (int i = 0; i < clips; ++i)
    std::copy(request.clipPlanes[static_cast<std::size_t>(i)].begin(), request.clipPlanes[static_cast<std::size_t>(i)].end(),
              clip.begin() + 4 * i);
  glUniform1i(p.clipCount, clips);
  glUniform4fv(p.clipPlanes, kMaxClipPlanes, clip.data());
  const bool shading = request.shading.enabled && request.path == TexturePath::Texture3D;
  glUniform1i(p.shading, shading ? 1 : 0);
  const float g = textures_.texelRange() / 65535.0f;
  glUniform3f(p.gradientScale, g / (2 * v.spacing[0]), g / (2 * v.spacing[1]), g / (2 * v.spacing[2]));
  glUniform4f(p.lighting, request.shading.ambient, request.shading.diffuse, request.shading.specular,
              request.shading.shininess);
  glUniform1f(p.gradientThreshold, request.shading.gradientThreshold);
  setUniforms2D(p, request);
  glUniform1i(p.jitter, pre && request.jitter ? 1 : 0);
}

void SliceRenderer::draw3D(const SliceRequest& request, const SlicePlanes& planes, const SliceProgram& p) {
  const Volume& v = *request.volume;
  const Box box = volumeBox(v);
  glUseProgram(p.program);
  setCommonUniforms(p, request, planes);
  glUniform1i(p.volume, 0);
  // Several texture bricks are drawn one after the other, so for "over" they must go back to
  // front; for a grid of equal boxes the order of their centres along the view is a valid one.
  const auto& bricks = textures_.bricks();
  std::vector<std::size_t> order(bricks.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<float> depth(bricks.size());
  for (std::size_t t = 0; t < bricks.size(); ++t) depth[t] = dot(planes.normal, regionBox(v, box, bricks[t].layout.lo, bricks[t].layout.hi).center());
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return depth[a] > depth[b]; });
  for (std::size_t t : order) {
    const TextureBrick& layout = bricks[t].layout;
    Vec3 scale, offset, step;
    for (int a = 0; a < 3; ++a) {
      const auto ua = static_cast<std::size_t>(a);
      const float stored = static_cast<float>(layout.storedHi[ua] - layout.storedLo[ua]);
      scale[a] = 1.0f / (v.spacing[ua] * stored);
      offset[a] = (-box.min[a] / v.spacing[ua] - static_cast<float>(layout.storedLo[ua])) / stored;
      step[a] = 1.0f / stored;
    }
    glUniform3f(p.tcScale, scale.x, scale.y, scale.z);
    glUniform3f(p.tcOffset, offset.x, offset.y, offset.z);
    glUniform3f(p.voxelStep, step.x, step.y, step.z);
    vertices_.clear();
    for (float d : planes.distances) appendPlane(drawBoxes_[t], request, planes.normal, d);
    if (vertices_.empty()) continue;
    if (twoD_) {
      glActiveTexture(GL_TEXTURE6);
      glBindTexture(GL_TEXTURE_3D, gradientTextures_.bricks()[t].texture);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_3D, bricks[t].texture);
    glVertexPointer(3, GL_FLOAT, 0, vertices_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size() / 3));
  }
  glActiveTexture(GL_TEXTURE6);
  glBindTexture(GL_TEXTURE_3D, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_3D, 0);
}

bool SliceRenderer::render(const SliceRequest& request, std::string& error) {
  if (!request.volume || request.volume->empty() || !request.table || request.table->empty() || request.slices < 1)
    return true;
  if (!shaders_.build(error)) return false;
  const Volume& v = *request.volume;
  GLint previousProgram = 0, previousUnit = GL_TEXTURE0;
  glGetIntegerv(GL_CURRENT_PROGRAM, &previousProgram);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &previousUnit);
  glPushAttrib(GL_ALL_ATTRIB_BITS);
  glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS);
  if (!textures_.holds(request.volume, request.volumeRevision, request.path, request.maxBrickBytes, request.brickAlign)) {
    textures_.upload(request.volume, request.volumeRevision, request.path, request.maxBrickBytes, request.brickAlign,
                     request.statistics);
    drawBoxesValid_ = false;
  }
  glActiveTexture(GL_TEXTURE0);
  lut_.update(*request.table, request.tableRevision, request.statistics);
  if (preIntegrating(request)) preIntegrated_.update(*request.preIntegrated, request.preIntegratedRevision, request.statistics);
  twoD_ = prepare2D(request, error);
  updateDrawBoxes(request);
  countBricks(request);
  const SlicePlanes planes = request.path == TexturePath::Texture3D
                                 ? viewAlignedPlanes(volumeBox(v), request.viewDirection, request.slices)
                                 : objectAlignedPlanes(volumeBox(v), request.viewDirection, request.slices);
  bool ok = !planes.distances.empty();
  const SliceProgram* program3D = &shaders_.slices3D;
  if (ok && request.path == TexturePath::Texture3D && request.interpolation == Interpolation::Cubic) {
    program3D = shaders_.cubic3D(error);
    ok = program3D != nullptr;
  }
  if (ok) updateMargin(request, planes);
  if (ok && !accumulation_.begin(request.depthTest)) {
    error = "the float accumulation frame buffer is not complete on this GL";
    ok = false;
  }
  if (ok) {
    // Opaque geometry already drawn: the buffer holds the frame's depth, slices behind it fail.
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    const int clips = std::min<int>(static_cast<int>(request.clipPlanes.size()), kMaxClipPlanes);
    for (int i = 0; i < kMaxClipPlanes; ++i) {
      if (i < clips) {
        glEnable(static_cast<GLenum>(GL_CLIP_DISTANCE0 + i));
      } else {
        glDisable(static_cast<GLenum>(GL_CLIP_DISTANCE0 + i));
      }
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_3D);
    glEnable(GL_BLEND);
    if (request.mode == CompositingMode::Mip) {
      glBlendEquation(GL_MAX);
      glBlendFunc(GL_ONE, GL_ONE);
    } else {
      glBlendEquation(GL_FUNC_ADD);
      glBlendFunc(GL_ONE, request.mode == CompositingMode::Alpha ? GL_ONE_MINUS_SRC_ALPHA : GL_ONE);
    }
    glActiveTexture(GL_TEXTURE7);
    glBindTexture(GL_TEXTURE_2D, preIntegrating(request) ? preIntegrated_.texture() : 0);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_2D, twoD_ ? lut2D_.texture() : 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, lut_.texture());
    glEnableClientState(GL_VERTEX_ARRAY);
    if (request.path == TexturePath::Texture3D) {
      draw3D(request, planes, *program3D);
    } else {
      draw2D(request, planes);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glActiveTexture(GL_TEXTURE7);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE5);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDisable(GL_DEPTH_TEST);
    for (int i = 0; i < kMaxClipPlanes; ++i) glDisable(static_cast<GLenum>(GL_CLIP_DISTANCE0 + i));
    accumulation_.compositeOver(shaders_.composite, shaders_.compositeTexture);
    if (request.statistics) {
      request.statistics->slices = static_cast<int>(planes.distances.size());
      ++request.statistics->frames;
      if (twoD_) ++request.statistics->frames2D;
    }
  }
  glPopClientAttrib();
  glPopAttrib();
  glUseProgram(static_cast<GLuint>(previousProgram));
  glActiveTexture(static_cast<GLenum>(previousUnit));
  return ok;
}

void SliceRenderer::release() {
  shaders_.release();
  textures_.release();
  lut_.release();
  preIntegrated_.release();
  gradientTextures_.release();
  lut2D_.release();
  accumulation_.release();
  drawBoxesValid_ = false;
}

} // namespace shapetf::internal
