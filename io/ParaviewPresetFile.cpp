#include <ShapeTF/io/ParaviewPresetFile.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/PresetValidation.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

namespace shapetf {
namespace {

using nlohmann::json;

std::vector<double> numbers(const json& preset, const char* key, const std::string& where) {
  const auto it = preset.find(key);
  if (it == preset.end()) throw Error(where + ": has no \"" + key + "\" member");
  if (!it->is_array()) throw Error(where + ": \"" + key + "\" is not an array");
  if (it->size() % 4 != 0) {
    throw Error(where + ": \"" + key + "\" has " + std::to_string(it->size()) + " numbers, not a multiple of 4");
  }
  std::vector<double> out;
  for (size_t i = 0; i < it->size(); ++i) {
    const json& v = (*it)[i];
    if (!v.is_number()) throw Error(where + ": \"" + key + "\" entry " + std::to_string(i) + " is " + v.dump() + ", not a number");
    out.push_back(v.get<double>());
  }
  return out;
}

VolumePropertyPreset fromObject(const json& o, const std::string& fileName, size_t index) {
  VolumePropertyPreset p;
  if (!o.is_object()) throw Error(fileName + ": entry " + std::to_string(index) + " is not a JSON object");
  const auto name = o.find("Name");
  if (name == o.end() || !name->is_string()) {
    throw Error(fileName + ": entry " + std::to_string(index) + " has no \"Name\" string");
  }
  p.name = name->get<std::string>();
  const std::string where = presetContext(fileName, p.name);
  const auto space = o.find("ColorSpace");
  if (space != o.end()) {
    if (!space->is_string()) throw Error(where + ": \"ColorSpace\" is not a string");
    p.colorSpace = space->get<std::string>();
    if (p.colorSpace != "RGB") {
      p.warnings.push_back(where + ": ColorSpace " + p.colorSpace + " is interpolated in RGB by ShapeTF");
    }
  }
  const auto rgb = numbers(o, "RGBPoints", where);
  for (size_t i = 0; i < rgb.size(); i += 4) p.colors.push_back({rgb[i], rgb[i + 1], rgb[i + 2], rgb[i + 3]});
  const auto alpha = numbers(o, "Points", where);
  bool curved = false;
  for (size_t i = 0; i < alpha.size(); i += 4) {
    p.opacity.push_back({alpha[i], alpha[i + 1]});
    curved = curved || alpha[i + 2] != 0.5 || alpha[i + 3] != 0.0;
  }
  if (curved) p.warnings.push_back(where + ": opacity midpoints/sharpness other than 0.5/0 are read as linear segments");
  validatePreset(p, fileName);
  return p;
}

} // namespace

std::vector<VolumePropertyPreset> parseParaviewPresets(const std::string& text, const std::string& fileName) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw Error(fileName + ": malformed JSON at byte " + std::to_string(e.byte) + " (" + e.what() + ")");
  } catch (const json::exception& e) {
    throw Error(fileName + ": unreadable JSON (" + std::string(e.what()) + ")");
  }
  std::vector<VolumePropertyPreset> out;
  if (doc.is_object()) {
    out.push_back(fromObject(doc, fileName, 0));
  } else if (doc.is_array()) {
    for (size_t i = 0; i < doc.size(); ++i) out.push_back(fromObject(doc[i], fileName, i));
  } else {
    throw Error(fileName + ": is neither a JSON array of presets nor one preset object");
  }
  if (out.empty()) throw Error(fileName + ": holds no preset");
  return out;
}

std::vector<VolumePropertyPreset> readParaviewPresets(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return parseParaviewPresets(text.str(), path);
}

std::string writeParaviewPresets(const std::vector<VolumePropertyPreset>& presets) {
  json doc = json::array();
  for (const auto& p : presets) {
    json rgb = json::array(), points = json::array();
    for (const auto& c : p.colors) rgb.insert(rgb.end(), {c.x, c.r, c.g, c.b});
    for (const auto& o : p.opacity) points.insert(points.end(), {o.x, o.alpha, 0.5, 0.0});
    doc.push_back({{"ColorSpace", "RGB"}, {"Name", p.name}, {"Points", points}, {"RGBPoints", rgb}});
  }
  // A name read from XML need not be valid UTF-8, which JSON requires: such bytes become U+FFFD.
  return doc.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

} // namespace shapetf
