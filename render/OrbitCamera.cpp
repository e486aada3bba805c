#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/SbLine.h>
#include <Inventor/SbViewVolume.h>
#include <Inventor/nodes/SoOrthographicCamera.h>

#include <cmath>

namespace ShapeTF {

shapetf::Vec3 orbitDirection(float azimuthDegrees, float elevationDegrees) {
  const double az = azimuthDegrees * M_PI / 180.0, el = elevationDegrees * M_PI / 180.0;
  return shapetf::normalize({static_cast<float>(std::sin(az) * std::cos(el)), static_cast<float>(std::cos(az) * std::cos(el)),
                             static_cast<float>(-std::sin(el))});
}

SoOrthographicCamera* makeOrbitCamera(const shapetf::Box& box, float azimuthDegrees, float elevationDegrees, int width,
                                      int height) {
  const shapetf::Vec3 dir = orbitDirection(azimuthDegrees, elevationDegrees);
  const shapetf::Vec3 c = box.center();
  const float diagonal = shapetf::length(box.size());
  auto* camera = new SoOrthographicCamera;
  const shapetf::Vec3 eye = c - dir * (2.0f * diagonal);
  camera->position.setValue(eye.x, eye.y, eye.z);
  // Up is +z unless looking (almost) straight along z; then the azimuth's forward direction.
  SbVec3f up(0, 0, 1);
  if (std::fabs(dir.z) > 0.999f) {
    const double az = azimuthDegrees * M_PI / 180.0;
    up.setValue(static_cast<float>(std::sin(az)), static_cast<float>(std::cos(az)), 0);
  }
  camera->pointAt(SbVec3f(c.x, c.y, c.z), up);
  camera->height = diagonal;
  camera->aspectRatio = static_cast<float>(width) / static_cast<float>(height);
  camera->nearDistance = diagonal;
  camera->farDistance = 3.0f * diagonal;
  camera->focalDistance = 2.0f * diagonal;
  return camera;
}

shapetf::ReferenceView referenceView(const SoOrthographicCamera& camera, int width, int height) {
  const SbViewVolume vv = camera.getViewVolume(static_cast<float>(width) / static_cast<float>(height));
  shapetf::ReferenceView view;
  view.width = width;
  view.height = height;
  view.rayThroughPixel = [vv, width, height](int x, int y) {
    SbLine line;
    vv.projectPointToLine(SbVec2f((static_cast<float>(x) + 0.5f) / static_cast<float>(width),
                                  (static_cast<float>(y) + 0.5f) / static_cast<float>(height)),
                          line);
    const SbVec3f p = line.getPosition(), d = line.getDirection();
    return shapetf::Ray{{p[0], p[1], p[2]}, {d[0], d[1], d[2]}};
  };
  return view;
}

} // namespace ShapeTF
