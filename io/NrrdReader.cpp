#include <ShapeTF/io/NrrdReader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/VoxelConversion.h>
#include <ShapeTF/io/VoxelFile.h>
#include <ShapeTF/internal/NrrdHeader.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <vector>

namespace shapetf {
namespace {

using namespace internal::nrrd;

enum class Encoding { RAW, GZIP, ASCII };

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
