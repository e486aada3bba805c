#include <ShapeTF/io/SlicerPresetFile.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/PresetValidation.h>

#include <tinyxml2.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace shapetf {
namespace {

// One token as a double, or an error naming it; strtod alone would accept "1.5abc" as 1.5.
double parseNumber(const std::string& token, const std::string& where, const std::string& what) {
  const char* begin = token.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (token.empty() || end != begin + token.size() || errno == ERANGE) {
    throw Error(where + ": " + what + " has \"" + token + "\", which is not a number");
  }
  return v;
}

std::vector<std::string> tokens(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

// "count v0 v1 ..." with count == number of values and a multiple of `stride`.
std::vector<double> parseCounted(const std::string& text, int stride, const std::string& where,
                                 const std::string& what) {
  const auto t = tokens(text);
  if (t.empty()) throw Error(where + ": " + what + " is empty (expected \"count values...\")");
  const double count = parseNumber(t[0], where, what + " count");
  const size_t values = t.size() - 1;
  if (count != static_cast<double>(values)) {
    std::ostringstream s;
    s << where << ": " << what << " says " << t[0] << " values but has " << values;
    throw Error(s.str());
  }
  if (values % stride != 0) {
    std::ostringstream s;
    s << where << ": " << what << " has " << values << " values, not a multiple of " << stride;
    throw Error(s.str());
  }
  std::vector<double> out;
  out.reserve(values);
  for (size_t i = 1; i < t.size(); ++i) out.push_back(parseNumber(t[i], where, what + " value " + std::to_string(i)));
  return out;
}

void fillOpacity(std::vector<PresetOpacityPoint>& out, const std::vector<double>& v) {
  out.clear();
  for (size_t i = 0; i + 1 < v.size(); i += 2) out.push_back({v[i], v[i + 1]});
}

void fillColors(std::vector<PresetColorPoint>& out, const std::vector<double>& v) {
  out.clear();
  for (size_t i = 0; i + 3 < v.size(); i += 4) out.push_back({v[i], v[i + 1], v[i + 2], v[i + 3]});
}

int parseInterpolation(double v, const std::string& where) {
  if (v != 0.0 && v != 1.0) {
    std::ostringstream s;
    s << where << ": interpolation is " << v << ", expected 0 (nearest) or 1 (linear)";
    throw Error(s.str());
  }
  return static_cast<int>(v);
}

double parseScalar(const char* text, double fallback, const std::string& where, const std::string& what) {
  if (!text) return fallback;
  const auto t = tokens(text);
  if (t.size() != 1) throw Error(where + ": " + what + " is \"" + text + "\", expected one number");
  return parseNumber(t[0], where, what);
}

VolumePropertyPreset fromElement(const tinyxml2::XMLElement& e, const std::string& fileName, int index) {
  VolumePropertyPreset p;
  const char* name = e.Attribute("name");
  p.name = name ? name : "VolumeProperty " + std::to_string(index);
  const std::string where = presetContext(fileName, p.name);
  const char* opacity = e.Attribute("scalarOpacity");
  const char* color = e.Attribute("colorTransfer");
  if (!opacity) throw Error(where + ": has no scalarOpacity attribute");
  if (!color) throw Error(where + ": has no colorTransfer attribute");
  fillOpacity(p.opacity, parseCounted(opacity, 2, where, "scalarOpacity"));
  fillColors(p.colors, parseCounted(color, 4, where, "colorTransfer"));
  if (const char* g = e.Attribute("gradientOpacity")) fillOpacity(p.gradientOpacity, parseCounted(g, 2, where, "gradientOpacity"));
  p.interpolation = parseInterpolation(parseScalar(e.Attribute("interpolation"), 1, where, "interpolation"), where);
  p.shading.shade = parseScalar(e.Attribute("shade"), 0, where, "shade") != 0.0;
  p.shading.ambient = parseScalar(e.Attribute("ambient"), p.shading.ambient, where, "ambient");
  p.shading.diffuse = parseScalar(e.Attribute("diffuse"), p.shading.diffuse, where, "diffuse");
  p.shading.specular = parseScalar(e.Attribute("specular"), p.shading.specular, where, "specular");
  p.shading.specularPower = parseScalar(e.Attribute("specularPower"), p.shading.specularPower, where, "specularPower");
  validatePreset(p, fileName);
  return p;
}

void collect(const tinyxml2::XMLElement* e, const std::string& fileName, std::vector<VolumePropertyPreset>& out) {
  for (; e; e = e->NextSiblingElement()) {
    if (std::string(e->Name()) == "VolumeProperty") out.push_back(fromElement(*e, fileName, static_cast<int>(out.size())));
    collect(e->FirstChildElement(), fileName, out);
  }
}

std::vector<VolumePropertyPreset> parseXml(const std::string& text, const std::string& fileName) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    std::ostringstream s;
    s << fileName << " line " << doc.ErrorLineNum() << ": malformed XML (" << doc.ErrorName() << ")";
    throw Error(s.str());
  }
  std::vector<VolumePropertyPreset> out;
  collect(doc.RootElement(), fileName, out);
  if (out.empty()) throw Error(fileName + ": holds no VolumeProperty element");
  return out;
}

VolumePropertyPreset parseVp(const std::string& text, const std::string& fileName) {
  VolumePropertyPreset p;
  p.name = std::filesystem::path(fileName).stem().string();
  const std::string where = presetContext(fileName, p.name);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  }
  if (lines.size() != 9) {
    throw Error(where + ": a .vp file has 9 lines (interpolation, shade, diffuse, ambient, specular, "
                        "specularPower, scalar opacity, gradient opacity, colour transfer), this one has " +
                std::to_string(lines.size()));
  }
  p.interpolation = parseInterpolation(parseScalar(lines[0].c_str(), 1, where, "line 1 (interpolation)"), where);
  p.shading.shade = parseScalar(lines[1].c_str(), 0, where, "line 2 (shade)") != 0.0;
  p.shading.diffuse = parseScalar(lines[2].c_str(), 0, where, "line 3 (diffuse)");
  p.shading.ambient = parseScalar(lines[3].c_str(), 0, where, "line 4 (ambient)");
  p.shading.specular = parseScalar(lines[4].c_str(), 0, where, "line 5 (specular)");
  p.shading.specularPower = parseScalar(lines[5].c_str(), 0, where, "line 6 (specularPower)");
  fillOpacity(p.opacity, parseCounted(lines[6], 2, where, "line 7 (scalar opacity)"));
  fillOpacity(p.gradientOpacity, parseCounted(lines[7], 2, where, "line 8 (gradient opacity)"));
  fillColors(p.colors, parseCounted(lines[8], 4, where, "line 9 (colour transfer)"));
  validatePreset(p, fileName);
  return p;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string counted(const std::vector<PresetOpacityPoint>& points) {
  std::string s = std::to_string(2 * points.size());
  for (const auto& p : points) s += " " + formatNumber(p.x) + " " + formatNumber(p.alpha);
  return s;
}

std::string counted(const std::vector<PresetColorPoint>& points) {
  std::string s = std::to_string(4 * points.size());
  for (const auto& p : points) {
    s += " " + formatNumber(p.x) + " " + formatNumber(p.r) + " " + formatNumber(p.g) + " " + formatNumber(p.b);
  }
  return s;
}

// Slicer needs a gradient opacity; without one, full opacity at every gradient (its presets' "0 1 255 1").
std::vector<PresetOpacityPoint> gradientOrDefault(const VolumePropertyPreset& p) {
  if (!p.gradientOpacity.empty()) return p.gradientOpacity;
  return {{0.0, 1.0}, {255.0, 1.0}};
}

} // namespace

std::vector<VolumePropertyPreset> parseSlicerPresets(const std::string& text, const std::string& fileName) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw Error(fileName + ": is empty");
  if (text[first] == '<') return parseXml(text, fileName);
  return {parseVp(text, fileName)};
}

std::vector<VolumePropertyPreset> readSlicerPresets(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return parseSlicerPresets(text.str(), path);
}

const VolumePropertyPreset& findPreset(const std::vector<VolumePropertyPreset>& presets, const std::string& name,
                                       const std::string& fileName) {
  std::string names;
  for (const auto& p : presets) {
    if (p.name == name) return p;
    names += (names.empty() ? "" : ", ") + p.name;
  }
  throw Error(fileName + ": has no preset \"" + name + "\" (it has " + names + ")");
}

std::string writeSlicerPresetXml(const std::vector<VolumePropertyPreset>& presets) {
  tinyxml2::XMLPrinter printer;
  printer.PushHeader(false, true);
  printer.OpenElement("MRML");
  for (const auto& p : presets) {
    printer.OpenElement("VolumeProperty");
    printer.PushAttribute("name", p.name.c_str());
    printer.PushAttribute("interpolation", p.interpolation);
    printer.PushAttribute("shade", p.shading.shade ? 1 : 0);
    printer.PushAttribute("ambient", formatNumber(p.shading.ambient).c_str());
    printer.PushAttribute("diffuse", formatNumber(p.shading.diffuse).c_str());
    printer.PushAttribute("specular", formatNumber(p.shading.specular).c_str());
    printer.PushAttribute("specularPower", formatNumber(p.shading.specularPower).c_str());
    printer.PushAttribute("scalarOpacity", counted(p.opacity).c_str());
    printer.PushAttribute("gradientOpacity", counted(gradientOrDefault(p)).c_str());
    printer.PushAttribute("colorTransfer", counted(p.colors).c_str());
    printer.CloseElement();
  }
  printer.CloseElement();
  return printer.CStr();
}

std::string writeSlicerVp(const VolumePropertyPreset& p) {
  std::ostringstream s;
  s << p.interpolation << "\n"
    << (p.shading.shade ? 1 : 0) << "\n"
    << formatNumber(p.shading.diffuse) << "\n"
    << formatNumber(p.shading.ambient) << "\n"
    << formatNumber(p.shading.specular) << "\n"
    << formatNumber(p.shading.specularPower) << "\n"
    << counted(p.opacity) << "\n"
    << counted(gradientOrDefault(p)) << "\n"
    << counted(p.colors) << "\n";
  return s.str();
}

} // namespace shapetf
