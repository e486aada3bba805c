#include <ShapeTF/io/PresetValidation.h>

#include <ShapeTF/core/Error.h>

#include <cmath>
#include <sstream>

namespace shapetf {
namespace {

std::string number(double v) {
  std::ostringstream s;
  s.precision(9);
  s << v;
  return s.str();
}

template <class Point>
void checkPositions(const std::vector<Point>& points, const std::string& where, const char* what) {
  for (size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x)) {
      throw Error(where + ": " + what + " point " + std::to_string(i) + " has position " + number(points[i].x) +
                  ", not a finite number");
    }
    if (i > 0 && points[i].x < points[i - 1].x) {
      throw Error(where + ": " + what + " point " + std::to_string(i) + " at " + number(points[i].x) +
                  " lies left of point " + std::to_string(i - 1) + " at " + number(points[i - 1].x) +
                  ": positions must not decrease");
    }
  }
}

void checkUnit(double v, const std::string& where, const std::string& what) {
  if (!(v >= 0.0 && v <= 1.0)) throw Error(where + ": " + what + " is " + number(v) + ", outside [0, 1]");
}

} // namespace

std::string presetContext(const std::string& fileName, const std::string& presetName) {
  return fileName + ", preset \"" + presetName + "\"";
}

void validatePreset(const VolumePropertyPreset& preset, const std::string& fileName) {
  const std::string where = presetContext(fileName, preset.name);
  if (preset.opacity.empty()) throw Error(where + ": has no opacity points");
  if (preset.colors.empty()) throw Error(where + ": has no colour points");
  checkPositions(preset.opacity, where, "opacity");
  checkPositions(preset.colors, where, "colour");
  checkPositions(preset.gradientOpacity, where, "gradient opacity");
  for (size_t i = 0; i < preset.opacity.size(); ++i) {
    checkUnit(preset.opacity[i].alpha, where,
              "opacity of point " + std::to_string(i) + " (at " + number(preset.opacity[i].x) + ")");
  }
  for (size_t i = 0; i < preset.gradientOpacity.size(); ++i) {
    checkUnit(preset.gradientOpacity[i].alpha, where, "gradient opacity of point " + std::to_string(i));
  }
  for (size_t i = 0; i < preset.colors.size(); ++i) {
    const auto& c = preset.colors[i];
    const std::string at = " of colour point " + std::to_string(i) + " (at " + number(c.x) + ")";
    checkUnit(c.r, where, "red" + at);
    checkUnit(c.g, where, "green" + at);
    checkUnit(c.b, where, "blue" + at);
  }
  const auto& s = preset.shading;
  for (double v : {s.ambient, s.diffuse, s.specular, s.specularPower}) {
    if (!std::isfinite(v) || v < 0.0) {
      throw Error(where + ": shading value " + number(v) + " is not a finite number >= 0");
    }
  }
}

} // namespace shapetf
