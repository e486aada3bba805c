#include <ShapeTF/internal/VolumeBoxOutline.h>

#include <ShapeTF/internal/GLHeaders.h>

namespace shapetf::internal {

void drawBoxOutline(const BoxCorners& corners, bool points) {
  if (points) {
    glBegin(GL_POINTS);
    for (const auto& c : corners) glVertex3f(c[0], c[1], c[2]);
    glEnd();
    return;
  }
  glBegin(GL_LINES);
  // Each edge joins two corners that differ in one bit.
  for (int c = 0; c < 8; ++c)
    for (int bit = 1; bit < 8; bit <<= 1)
      if (!(c & bit)) {
        glVertex3f(corners[c][0], corners[c][1], corners[c][2]);
        glVertex3f(corners[c | bit][0], corners[c | bit][1], corners[c | bit][2]);
      }
  glEnd();
}

} // namespace shapetf::internal
