#include <ShapeTF/io/NrrdReader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/io/VoxelConversion.h>
#include <ShapeTF/io/VoxelFile.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

namespace shapetf {
namespace {

enum class Encoding { RAW, GZIP, ASCII };

struct Header {
  std::map<std::string, std::string> fields;
  std::vector<std::string> listFiles; // lines after "data file: LIST"
  std::uint64_t dataStart = 0;        // bytes up to and including the blank line (attached data)
  bool attached = false;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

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

float parseNumber(const std::string& file, const std::string& field, const std::string& text) {
  if (lower(text) == "nan") return std::nanf("");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw Error(file + ": " + field + " value \"" + text + "\" is not a number");
  return static_cast<float>(v);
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

// Patient orientation from "space directions" and "space origin" of a 3D volume, converted from
// the named "space" to LPS: RAS and LAS change sign; 3D-left-handed mirrors z (a left-handed world
// as LPS with the slices running inferior); other spaces without anatomical names (scanner-xyz,
// 3D-right-handed) are taken as LPS. A left-handed space without directions (as VTK's headsq)
// means the identity in that space.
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

// Splits "name.%03d.raw" into ("name.", "%03d") and ".raw", so that the file's text never reaches
// printf as a format. Exactly one %d/%i/%u conversion (flags 0/-/+/space, a width) is allowed; "%%"
// stands for a literal percent sign.
std::pair<std::pair<std::string, std::string>, std::string> splitPattern(const std::string& file,
                                                                          const std::string& pattern) {
  std::string prefix, conversion, suffix;
  bool found = false;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    std::string& out = found ? suffix : prefix;
    if (pattern[i] != '%') {
      out += pattern[i];
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && std::strchr("0-+ ", pattern[j])) ++j;
    std::size_t digits = 0;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j, ++digits;
    if (found || j >= pattern.size() || !std::strchr("diu", pattern[j]) || digits > 3)
      throw Error(file + ": \"data file\" pattern \"" + pattern + "\" needs exactly one %d (optionally like %03d)");
    conversion = pattern.substr(i, j - i) + "d";
    found = true;
    i = j;
  }
  if (!found) throw Error(file + ": \"data file\" pattern \"" + pattern + "\" has no %d");
  return {{prefix, conversion}, suffix};
}

// The data files in order, each with the number of samples it holds.
std::vector<std::string> dataFiles(const Header& h, const std::string& file, std::size_t& perFile,
                                   const std::array<std::int64_t, 3>& dims, int dimension) {
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  const auto resolve = [&](const std::string& name) {
    const std::filesystem::path p(name);
    return (p.is_absolute() ? p : dir / p).string();
  };
  const std::size_t total = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  perFile = total;
  const auto it = h.fields.find("datafile");
  if (it == h.fields.end()) {
    if (!h.attached) throw Error(file + ": a detached header (no blank line) needs a \"data file\" field");
    return {file};
  }
  std::vector<std::string> names;
  int subdim = dimension - 1;
  const auto w = words(it->second);
  if (!w.empty() && w[0] == "LIST") {
    if (w.size() > 1) subdim = static_cast<int>(parseInt(file, "data file", w[1]));
    for (const auto& n : h.listFiles)
      if (!n.empty()) names.push_back(resolve(n));
  } else if (w.size() >= 4 && w[0].find('%') != std::string::npos) {
    const long first = parseInt(file, "data file", w[1]), last = parseInt(file, "data file", w[2]),
               step = parseInt(file, "data file", w[3]);
    if (w.size() > 4) subdim = static_cast<int>(parseInt(file, "data file", w[4]));
    if (step == 0 || (last - first) / step < 0 || (last - first) / step > kMaxVolumeDimension)
      throw Error(file + ": \"data file\" range " + w[1] + " " + w[2] + " " + w[3] + " is not a valid sequence");
    const auto [before, after] = splitPattern(file, w[0]);
    for (long i = first; step > 0 ? i <= last : i >= last; i += step) {
      char number[32];
      std::snprintf(number, sizeof number, before.second.c_str(), static_cast<int>(i));
      names.push_back(resolve(before.first + number + after));
    }
  } else {
    return {resolve(it->second)};
  }
  if (subdim < 1 || subdim > dimension) throw Error(file + ": \"data file\" sub-dimension " + std::to_string(subdim) + " is invalid");
  std::size_t inFile = 1;
  for (int d = 0; d < subdim; ++d) inFile *= static_cast<std::size_t>(dims[d]);
  if (names.empty() || inFile * names.size() != total)
    throw Error(file + ": \"data file\" names " + std::to_string(names.size()) + " files of " + std::to_string(inFile) +
                " samples, but sizes make " + std::to_string(total) + " samples");
  perFile = inFile;
  return names;
}

void readAscii(const std::string& path, std::uint64_t start, VoxelType type, std::size_t count, unsigned char* dst) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": no such file");
  in.seekg(static_cast<std::streamoff>(start));
  const int size = voxelTypeSize(type);
  std::size_t i = 0;
  double lo = -2147483648.0, hi = 2147483647.0;
  switch (type) {
  case VoxelType::UNSIGNED_BYTE: lo = 0; hi = 255; break;
  case VoxelType::SIGNED_BYTE: lo = -128; hi = 127; break;
  case VoxelType::UNSIGNED_SHORT: lo = 0; hi = 65535; break;
  case VoxelType::SHORT: lo = -32768; hi = 32767; break;
  case VoxelType::INT: break;
  case VoxelType::FLOAT: lo = -3.4e38; hi = 3.4e38; break;
  }
  for (double v; i < count && in >> v; ++i) {
    if (!(v >= lo && v <= hi) || (type != VoxelType::FLOAT && v != std::floor(v)))
      throw Error(path + ": ascii sample " + std::to_string(i) + " (" + std::to_string(v) + ") does not fit type " +
                  voxelTypeName(type));
    unsigned char buf[4];
    switch (type) {
    case VoxelType::UNSIGNED_BYTE: { const auto x = static_cast<std::uint8_t>(v); std::memcpy(buf, &x, 1); break; }
    case VoxelType::SIGNED_BYTE: { const auto x = static_cast<std::int8_t>(v); std::memcpy(buf, &x, 1); break; }
    case VoxelType::UNSIGNED_SHORT: { const auto x = static_cast<std::uint16_t>(v); std::memcpy(buf, &x, 2); break; }
    case VoxelType::SHORT: { const auto x = static_cast<std::int16_t>(v); std::memcpy(buf, &x, 2); break; }
    case VoxelType::INT: { const auto x = static_cast<std::int32_t>(v); std::memcpy(buf, &x, 4); break; }
    case VoxelType::FLOAT: { const auto x = static_cast<float>(v); std::memcpy(buf, &x, 4); break; }
    }
    std::memcpy(dst + i * size, buf, size);
  }
  std::string rest;
  if (i < count) throw Error(path + ": truncated: " + std::to_string(i) + " ascii samples, the header says " + std::to_string(count));
  if (in >> rest) throw Error(path + ": more ascii samples than the " + std::to_string(count) + " the header says");
}

} // namespace

Volume readNrrdVolume(const std::string& file, int bitsUsed, const ProgressCallback& progress) {
  if (!std::filesystem::is_regular_file(file)) throw Error(file + ": no such file");
  const Header h = parseHeader(file);
  const VoxelType type = parseType(file, need(h, file, "type"));
  const int dimension = static_cast<int>(parseInt(file, "dimension", need(h, file, "dimension")));
  if (dimension != 2 && dimension != 3)
    throw Error(file + ": dimension " + need(h, file, "dimension") + " is not supported (2 or 3)");
  const auto sizeWords = words(need(h, file, "sizes"));
  if (static_cast<int>(sizeWords.size()) != dimension)
    throw Error(file + ": \"sizes\" has " + std::to_string(sizeWords.size()) + " values for dimension " + std::to_string(dimension));
  std::array<std::int64_t, 3> dims{{1, 1, 1}};
  for (int d = 0; d < dimension; ++d) dims[d] = parseInt(file, "sizes", sizeWords[d]);
  checkVolumeDimensions(file, dims);
  const std::string enc = lower(need(h, file, "encoding"));
  Encoding encoding;
  if (enc == "raw") encoding = Encoding::RAW;
  else if (enc == "gzip" || enc == "gz") encoding = Encoding::GZIP;
  else if (enc == "ascii" || enc == "text" || enc == "txt") encoding = Encoding::ASCII;
  else throw Error(file + ": encoding \"" + enc + "\" is not supported (raw, gzip, ascii are)");
  ByteOrder order = ByteOrder::LITTLE;
  if (voxelTypeSize(type) > 1 && encoding != Encoding::ASCII) {
    const std::string e = lower(need(h, file, "endian"));
    if (e == "big") order = ByteOrder::BIG;
    else if (e != "little") throw Error(file + ": endian \"" + e + "\" is neither little nor big");
  }
  std::int64_t byteSkip = 0, lineSkip = 0;
  if (const auto it = h.fields.find("byteskip"); it != h.fields.end()) byteSkip = parseInt(file, "byte skip", it->second);
  if (const auto it = h.fields.find("lineskip"); it != h.fields.end()) lineSkip = parseInt(file, "line skip", it->second);
  if (byteSkip < -1) throw Error(file + ": byte skip " + std::to_string(byteSkip) + " is invalid");
  if (byteSkip == -1 && encoding != Encoding::RAW) throw Error(file + ": byte skip -1 needs raw encoding");
  if (lineSkip < 0 || (lineSkip > 0 && encoding == Encoding::GZIP))
    throw Error(file + ": line skip " + std::to_string(lineSkip) + " is not supported here (raw or ascii data only)");

  std::size_t perFile = 0;
  const std::vector<std::string> files = dataFiles(h, file, perFile, dims, dimension);
  const std::size_t count = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  const std::size_t size = static_cast<std::size_t>(voxelTypeSize(type));
  const auto startOf = [&](const std::string& f) -> std::uint64_t {
    std::uint64_t start = f == file ? h.dataStart : 0;
    if (lineSkip > 0) {
      std::ifstream in(f, std::ios::binary);
      in.seekg(static_cast<std::streamoff>(start));
      std::string skipped;
      for (std::int64_t i = 0; i < lineSkip; ++i)
        if (!std::getline(in, skipped)) throw Error(f + ": truncated: fewer lines than the line skip " + std::to_string(lineSkip));
      start = static_cast<std::uint64_t>(in.tellg());
    }
    return start;
  };
  const auto skipOf = [&](std::uint64_t start) -> std::int64_t {
    if (encoding == Encoding::GZIP) return byteSkip;
    return byteSkip < 0 ? -1 : static_cast<std::int64_t>(start) + byteSkip;
  };
  // Sizes first, all files, before the voxels are allocated. Ascii needs at least one character and
  // one separator per sample.
  for (const auto& f : files) {
    if (!std::filesystem::is_regular_file(f)) throw Error(file + ": data file \"" + f + "\" does not exist");
    const std::uint64_t start = startOf(f);
    if (encoding != Encoding::ASCII) {
      checkVoxelFileSize(f, encoding == Encoding::GZIP, skipOf(start), perFile * size, start);
    } else {
      std::error_code ec;
      const std::uint64_t have = std::filesystem::file_size(f, ec);
      if (ec) throw Error(f + ": no such file");
      if (have < start || have - start + 1 < 2 * static_cast<std::uint64_t>(perFile))
        throw Error(f + ": truncated: " + std::to_string(have > start ? have - start : 0) +
                    " bytes of ascii data cannot hold " + std::to_string(perFile) + " samples");
    }
  }

  Volume vol;
  vol.dims = {{static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])}};
  vol.spacing = parseSpacing(h, file, dimension);
  checkVolumeSpacing(file, vol.spacing);
  parseOrientation(h, file, dimension, vol);
  std::vector<unsigned char> bytes(count * size);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const std::uint64_t start = startOf(files[i]);
    unsigned char* dst = bytes.data() + i * perFile * size;
    const float p0 = 0.7f * i / files.size(), p1 = 0.7f * (i + 1) / files.size();
    if (encoding == Encoding::ASCII) {
      readAscii(files[i], start + std::uint64_t(byteSkip), type, perFile, dst);
      reportProgress(file, progress, p1);
    } else {
      readVoxelFile(files[i], encoding == Encoding::GZIP, skipOf(start), perFile * size, dst, progress, p0, p1, start);
    }
  }
  samplesToVolume(file, {bytes.data(), count, type, encoding == Encoding::ASCII ? nativeByteOrder() : order},
                  1.0f, 0.0f, bitsUsed, vol, progress, 0.7f, 1.0f);
  return vol;
}

} // namespace shapetf
