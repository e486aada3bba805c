// The 2D-classification part of SliceRenderer (value x gradient magnitude, core/Classification2D.h):
// the gradient magnitude volume as 3D textures on exactly the value texture's bricks (unit 6),
// the 2D table as a linear RGBA32F table (unit 5). The gradient is uploaded once per gradient
// volume; a TF change uploads only the 2D table.
#include <ShapeTF/internal/SliceRenderer.h>

#include <ShapeTF/core/Classification2D.h>

#include <cmath>

namespace shapetf::internal {
namespace {

bool sameBricks(const std::vector<VolumeTextures::Brick3D>& a, const std::vector<VolumeTextures::Brick3D>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].layout.lo != b[i].layout.lo || a[i].layout.hi != b[i].layout.hi || a[i].layout.storedLo != b[i].layout.storedLo ||
        a[i].layout.storedHi != b[i].layout.storedHi)
      return false;
  }
  return true;
}

} // namespace

bool SliceRenderer::prepare2D(const SliceRequest& request, std::string& notice) {
  const auto& table2D = request.table->gradientTable;
  if (!request.gradient || !table2D || table2D->empty() || request.path != TexturePath::Texture3D || preIntegrating(request))
    return false;
  const Volume& g = *request.gradient;
  if (g.dims != request.volume->dims) {
    notice += "the gradient volume's size differs from the volume's; classifying in 1D (the value envelope)";
    return false;
  }
  if (!gradientTextures_.holds(request.gradient, request.gradientRevision, TexturePath::Texture3D, request.maxBrickBytes,
                               request.brickAlign)) {
    RenderStatistics uploadOnly;
    gradientTextures_.upload(request.gradient, request.gradientRevision, TexturePath::Texture3D, request.maxBrickBytes,
                             request.brickAlign, &uploadOnly);
    if (request.statistics) {
      ++request.statistics->gradientUploads;
      request.statistics->gradientTextureBytes = gradientTextures_.bytes();
    }
  }
  if (!sameBricks(textures_.bricks(), gradientTextures_.bricks())) {
    notice += "the gradient texture bricks differ from the value texture bricks (a constant volume in a bricked upload); "
              "classifying in 1D (the value envelope)";
    return false;
  }
  if (!lut2D_.update(table2D->rgba, request.tableRevision)) {
    notice += "the 2D lookup table of " + std::to_string(table2D->valueEntries) + " x " + std::to_string(table2D->gradientEntries) +
              " entries exceeds this GL's texture size; classifying in 1D (the value envelope)";
    return false;
  }
  if (lut2DRevision_ != request.tableRevision) {
    lut2DRevision_ = request.tableRevision;
    if (request.statistics) ++request.statistics->lut2DUploads;
  }
  return true;
}

void SliceRenderer::setUniforms2D(const SliceProgram& p, const SliceRequest& request) {
  glUniform1i(p.twoD, twoD_ ? 1 : 0);
  glUniform1i(p.lut2D, 5);
  glUniform1i(p.gradientVolume, 6);
  if (!twoD_) return;
  const Classification2D& t = *request.table->gradientTable;
  const Volume& g = *request.gradient;
  // y = (m - gradientMin) / span * M - 0.5 with m = offset + scale * texelRange * texel.
  const double k = t.gradientEntries / (static_cast<double>(t.gradientMax) - static_cast<double>(t.gradientMin));
  const double perTexel = static_cast<double>(g.valueScale) * gradientTextures_.texelRange();
  glUniform1i(p.lut2DEntries, t.valueEntries);
  glUniform1i(p.lut2DRows, t.gradientEntries);
  glUniform2f(p.gradientMap, static_cast<float>(k * perTexel),
              static_cast<float>(k * (static_cast<double>(g.valueOffset) - static_cast<double>(t.gradientMin)) - 0.5));
}

} // namespace shapetf::internal
