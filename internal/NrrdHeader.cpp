#include <ShapeTF/internal/NrrdHeader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/VolumeGeometry.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

namespace shapetf::internal::nrrd {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

float parseNumber(const std::string& file, const std::string& field, const std::string& text) {
  if (lower(text) == "nan") return std::nanf("");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw Error(file + ": " + field + " value \"" + text + "\" is not a number");
  return static_cast<float>(v);
}

// "(a,b,c) (d,e,f) ..." with "none" for a non-spatial axis (nullopt): the vectors of `field`.
std::vector<std::optional<std::vector<double>>> parseVectors(const std::string& file, const std::string& field,
                                                              const std::string& s) {
  std::vector<std::optional<std::vector<double>>> out;
  for (std::size_t pos = 0;;) {
    while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    if (pos >= s.size()) break;
    if (s.compare(pos, 4, "none") == 0) {
      out.emplace_back();
      pos += 4;
      continue;
    }
    const auto close = s.find(')', pos);
    if (s[pos] != '(' || close == std::string::npos) throw Error(file + ": malformed \"" + field + "\" \"" + s + "\"");
    std::string inner = s.substr(pos + 1, close - pos - 1);
    std::replace(inner.begin(), inner.end(), ',', ' ');
    std::vector<double> v;
    for (const auto& w : words(inner)) v.push_back(parseNumber(file, field, w));
    out.emplace_back(v);
    pos = close + 1;
  }
  return out;
}

} // namespace

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

Header parseHeader(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file + ": no such file");
  std::string line;
  if (!std::getline(in, line) || line.rfind("NRRD000", 0) != 0)
    throw Error(file + ": not a NRRD file (the first line must be NRRD0001..NRRD0005)");
  Header h;
  bool inList = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      h.attached = true;
      break;
    }
    if (inList) {
      h.listFiles.push_back(trim(line));
      continue;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue; // key/value pairs: not ours
    const auto colon = line.find(": ");
    if (colon == std::string::npos) throw Error(file + ": malformed header line \"" + line + "\"");
    std::string key = lower(trim(line.substr(0, colon)));
    key.erase(std::remove(key.begin(), key.end(), ' '), key.end()); // "data file" == "datafile"
    h.fields[key] = trim(line.substr(colon + 2));
    if (key == "datafile" && h.fields[key].rfind("LIST", 0) == 0) inList = true;
  }
  h.dataStart = h.attached ? static_cast<std::uint64_t>(in.tellg()) : 0;
  return h;
}

const std::string& need(const Header& h, const std::string& file, const std::string& key) {
  const auto it = h.fields.find(key);
  if (it == h.fields.end()) throw Error(file + ": the header has no \"" + key + "\" field");
  return it->second;
}

VoxelType parseType(const std::string& file, const std::string& t) {
  static const std::map<std::string, VoxelType> types = {
      {"signed char", VoxelType::SIGNED_BYTE}, {"int8", VoxelType::SIGNED_BYTE}, {"int8_t", VoxelType::SIGNED_BYTE},
      {"uchar", VoxelType::UNSIGNED_BYTE}, {"unsigned char", VoxelType::UNSIGNED_BYTE},
      {"uint8", VoxelType::UNSIGNED_BYTE}, {"uint8_t", VoxelType::UNSIGNED_BYTE},
      {"short", VoxelType::SHORT}, {"short int", VoxelType::SHORT}, {"signed short", VoxelType::SHORT},
      {"signed short int", VoxelType::SHORT}, {"int16", VoxelType::SHORT}, {"int16_t", VoxelType::SHORT},
      {"ushort", VoxelType::UNSIGNED_SHORT}, {"unsigned short", VoxelType::UNSIGNED_SHORT},
      {"unsigned short int", VoxelType::UNSIGNED_SHORT}, {"uint16", VoxelType::UNSIGNED_SHORT},
      {"uint16_t", VoxelType::UNSIGNED_SHORT}, {"int", VoxelType::INT}, {"signed int", VoxelType::INT},
      {"int32", VoxelType::INT}, {"int32_t", VoxelType::INT}, {"float", VoxelType::FLOAT}};
  const auto it = types.find(lower(t));
  if (it == types.end())
    throw Error(file + ": type \"" + t + "\" is not supported (8/16/32-bit signed integers, 8/16-bit unsigned "
                "integers and float are)");
  return it->second;
}

long parseInt(const std::string& file, const std::string& field, const std::string& text) {
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0')
    throw Error(file + ": " + field + " value \"" + text + "\" is not an integer");
  return static_cast<long>(v);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::array<float, 3> parseSpacing(const Header& h, const std::string& file, int dimension) {
  std::array<float, 3> sp{{1.0f, 1.0f, 1.0f}};
  if (const auto it = h.fields.find("spacings"); it != h.fields.end()) {
    const auto w = words(it->second);
    if (static_cast<int>(w.size()) != dimension)
      throw Error(file + ": \"spacings\" has " + std::to_string(w.size()) + " values for dimension " +
                  std::to_string(dimension));
    for (int d = 0; d < dimension; ++d) {
      const float v = parseNumber(file, "spacings", w[d]);
      if (!std::isnan(v)) sp[d] = std::fabs(v);
    }
  } else if (const auto dir = h.fields.find("spacedirections"); dir != h.fields.end()) {
    // The vector lengths are the spacings.
    const auto vectors = parseVectors(file, "space directions", dir->second);
    for (int d = 0; d < dimension && d < static_cast<int>(vectors.size()); ++d) {
      if (!vectors[d]) continue;
      const auto& v = *vectors[d];
      double len2 = 0.0;
      for (const double c : v) len2 += c * c;
      if (len2 > 0.0) sp[d] = static_cast<float>(std::sqrt(len2));
    }
  }
  return sp;
}

void parseOrientation(const Header& h, const std::string& file, int dimension, Volume& vol) {
  if (dimension != 3) return;
  std::array<double, 3> sign{{1.0, 1.0, 1.0}};
  std::string name;
  if (const auto sp = h.fields.find("space"); sp != h.fields.end()) name = lower(sp->second);
  if (name == "right-anterior-superior" || name == "ras") sign = {{-1.0, -1.0, 1.0}};
  else if (name == "left-anterior-superior" || name == "las") sign = {{1.0, -1.0, 1.0}};
  else if (name == "3d-left-handed" || name == "3d-left-handed-time") sign = {{1.0, 1.0, -1.0}};
  std::vector<std::optional<std::vector<double>>> vectors(3);
  if (const auto dir = h.fields.find("spacedirections"); dir != h.fields.end()) {
    vectors = parseVectors(file, "space directions", dir->second);
    if (static_cast<int>(vectors.size()) != dimension)
      throw Error(file + ": \"space directions\" has " + std::to_string(vectors.size()) + " vectors for dimension 3");
    for (const auto& v : vectors)
      if (v && v->size() != 3) throw Error(file + ": \"space directions\" needs vectors of 3 values: \"" + dir->second + "\"");
  } else if (sign[2] > 0.0) {
    return; // no directions, nothing to turn
  }
  std::array<std::array<double, 3>, 3> axes{};
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) axes[a][c] = (vectors[a] ? (*vectors[a])[c] : (a == c ? 1.0 : 0.0)) * sign[c];
  std::array<double, 3> origin{};
  if (const auto o = h.fields.find("spaceorigin"); o != h.fields.end()) {
    const auto v = parseVectors(file, "space origin", o->second);
    if (v.size() != 1 || !v[0] || v[0]->size() != 3) throw Error(file + ": \"space origin\" \"" + o->second + "\" is not one 3D vector");
    for (int c = 0; c < 3; ++c) origin[c] = (*v[0])[c] * sign[c];
  }
  setVolumeOrientation(vol, axes, origin, file + ": space directions");
}

} // namespace shapetf::internal::nrrd
