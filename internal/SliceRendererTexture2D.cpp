// The 2D-texture path of SliceRenderer (TextureMode TEXTURE_2D): object-aligned slices of the
// stack of 2D textures closest to the view, each blended from its two neighbouring voxel layers
// (post) or from a run of four layers (pre-integrated slabs; the fast program for the slabs that
// stay inside the box). The 3D path and the frame's set-up are in SliceRenderer.cpp.
#include <ShapeTF/internal/SliceRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace shapetf::internal {

void SliceRenderer::draw2D(const SliceRequest& request, const SlicePlanes& planes) {
  const SliceProgram& p = shaders_.slices2D;
  const Volume& v = *request.volume;
  const Box box = volumeBox(v);
  const int axis = dominantAxis(planes.normal);
  const int u = axis == 0 ? 1 : 0;
  const int w = axis == 2 ? 1 : 2;
  Vec3 planeU, planeV, scale, offset, stackAxis;
  planeU[u] = 1.0f;
  planeV[w] = 1.0f;
  stackAxis[axis] = 1.0f;
  for (int a = 0; a < 3; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    scale[a] = 1.0f / (v.spacing[ua] * static_cast<float>(v.dims[ua]));
    offset[a] = -box.min[a] * scale[a];
  }
  const int layers = v.dims[static_cast<std::size_t>(axis)];
  const bool pre = preIntegrating(request);
  // Pre-integrated slabs that stay inside the box take the fast program (SliceShaders::fast2D):
  // the plane's part inside the box shrunk laterally by the slab's reach, on slices whose slab
  // stays inside along the axis; jitter moves the samples per pixel, so it keeps the general one.
  const SliceProgram* fast = nullptr;
  if (pre && !request.jitter && raysAlongNormal_) {
    std::string ignored; // a failing variant falls back to the general program, which is checked
    fast = shaders_.fast2D(std::clamp(request.subSlabs, 1, kMaxSubSlabs) + 1, ignored);
  }
  auto setUniforms = [&](const SliceProgram& q) {
    glUseProgram(q.program);
    setCommonUniforms(q, request, planes);
    glUniform1i(q.slice0, 0);
    glUniform1i(q.slice1, 2);
    glUniform1i(q.slice2, 3);
    glUniform1i(q.slice3, 4);
    glUniform3f(q.planeU, planeU.x, planeU.y, planeU.z);
    glUniform3f(q.planeV, planeV.x, planeV.y, planeV.z);
    glUniform3f(q.tcScale, scale.x, scale.y, scale.z);
    glUniform3f(q.tcOffset, offset.x, offset.y, offset.z);
    glUniform3f(q.stackAxis, stackAxis.x, stackAxis.y, stackAxis.z);
    glUniform1f(q.layerCount, static_cast<float>(layers));
  };
  if (fast) setUniforms(*fast);
  setUniforms(p);
  const GLuint general = p.program;
  GLuint current = general;
  auto use = [&](GLuint program) {
    if (program != current) glUseProgram(program);
    current = program;
  };
  const auto& stack = textures_.stack(axis);
  const float layerSpacing = v.spacing[static_cast<std::size_t>(axis)];
  // Layer coordinate (voxel centres at integers) of a distance along the normal.
  auto layerAt = [&](float d) { return (d / planes.normal[axis] - box.min[axis]) / layerSpacing - 0.5f; };
  auto layer = [&](int k) { return stack[static_cast<std::size_t>(std::clamp(k, 0, layers - 1))]; };
  auto bind = [&](GLenum unit, int k) {
    glActiveTexture(unit);
    glBindTexture(GL_TEXTURE_2D, layer(k));
  };
  // A slab spans planes.spacing along the axis (a jittered one reaches over two): four layers
  // hold it when that is at most two layers (three with jitter); coarser slices (interaction)
  // take every stride-th layer.
  const float reach = request.jitter ? 2.0f / 3.0f : 0.5f;
  const int stride = std::max(1, static_cast<int>(std::ceil(planes.spacing / layerSpacing * reach - 1e-4f)));
  glUniform1f(p.layerStride, static_cast<float>(stride));
  Box inner = volumeBox_;
  inner.min[u] += margin_;
  inner.max[u] -= margin_;
  inner.min[w] += margin_;
  inner.max[w] -= margin_;
  inner.min[axis] = -std::numeric_limits<float>::infinity(); // the slice decides along the axis
  inner.max[axis] = std::numeric_limits<float>::infinity();
  const float along0 = volumeBox_.min[axis] + 0.5f * planes.spacing, along1 = volumeBox_.max[axis] - 0.5f * planes.spacing;
  for (float d : planes.distances) {
    vertices_.clear();
    innerVertices_.clear();
    const float x = d / planes.normal[axis];
    const bool fastSlice = fast && x >= along0 && x <= along1;
    appendPlane(drawBoxes_[0], request, planes.normal, d, fastSlice ? &inner : nullptr, &innerVertices_);
    if (!innerVertices_.empty()) {
      // Sample j lies at d + (j / (n - 1) - 1/2) spacing along the normal for every fragment.
      use(fast->program);
      const int samples = std::clamp(request.subSlabs, 1, kMaxSubSlabs) + 1;
      float weight[4] = {0, 0, 0, 0};
      for (int j = 0; j < samples; ++j) {
        const float k = layerAt(d + (static_cast<float>(j) / static_cast<float>(samples - 1) - 0.5f) * planes.spacing);
        const float k0 = std::floor(k);
        weight[j] = k - k0;
        bind(static_cast<GLenum>(GL_TEXTURE0 + SliceShaders::kFastFirstUnit + 2 * j), static_cast<int>(k0));
        bind(static_cast<GLenum>(GL_TEXTURE0 + SliceShaders::kFastFirstUnit + 2 * j + 1), static_cast<int>(k0) + 1);
      }
      glUniform4f(fast->pairWeight, weight[0], weight[1], weight[2], weight[3]);
      glVertexPointer(3, GL_FLOAT, 0, innerVertices_.data());
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(innerVertices_.size() / 3));
    }
    if (vertices_.empty()) continue;
    use(general);
    if (pre) {
      const float k = std::min(layerAt(d - 0.5f * planes.spacing), layerAt(d + 0.5f * planes.spacing)) -
                      (request.jitter ? 0.5f * planes.spacing / layerSpacing : 0.0f);
      const int base = static_cast<int>(std::floor(k));
      glUniform1f(p.layerBase, static_cast<float>(base));
      bind(GL_TEXTURE0, base);
      bind(GL_TEXTURE2, base + stride);
      bind(GL_TEXTURE3, base + 2 * stride);
      bind(GL_TEXTURE4, base + 3 * stride);
    } else {
      const float k = layerAt(d);
      const float k0f = std::floor(k);
      int k0 = static_cast<int>(k0f), k1 = k0 + 1;
      float weight = k - k0f;
      if (k0 < 0) { k0 = k1 = 0; weight = 0.0f; }
      if (k1 > layers - 1) { k0 = k1 = layers - 1; weight = 0.0f; }
      glUniform1f(p.sliceWeight, weight);
      bind(GL_TEXTURE0, k0);
      bind(GL_TEXTURE2, k1);
    }
    glVertexPointer(3, GL_FLOAT, 0, vertices_.data());
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size() / 3));
  }
  for (int unit = SliceShaders::kFastFirstUnit + 7; unit >= 2; --unit) {
    if (unit >= 5 && unit < SliceShaders::kFastFirstUnit) continue;
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, 0);
}

} // namespace shapetf::internal
