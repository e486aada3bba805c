#include <ShapeTF/io/VolumeLoader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/io/DicomReader.h>
#include <ShapeTF/io/NiftiReader.h>
#include <ShapeTF/io/NrrdReader.h>
#include <ShapeTF/io/RawReader.h>
#include <ShapeTF/io/VoxelConversion.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace shapetf {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The first n bytes of the file, decompressed if it is gzip; fewer when the file is shorter.
std::string head(const std::string& file, unsigned n) {
  gzFile f = gzopen(file.c_str(), "rb");
  if (!f) return {};
  std::string buf(n, '\0');
  const int got = gzread(f, buf.data(), n);
  gzclose(f);
  buf.resize(got > 0 ? static_cast<std::size_t>(got) : 0);
  return buf;
}

bool isNifti(const std::string& h) {
  if (h.size() < 348) return false;
  const bool magic = std::memcmp(h.data() + 344, "n+1\0", 4) == 0 || std::memcmp(h.data() + 344, "ni1\0", 4) == 0;
  const unsigned char* b = reinterpret_cast<const unsigned char*>(h.data());
  const bool size348 = (b[0] == 0x5c && b[1] == 0x01 && b[2] == 0 && b[3] == 0) ||
                       (b[0] == 0 && b[1] == 0 && b[2] == 0x01 && b[3] == 0x5c);
  return magic && size348;
}

} // namespace

VolumeFormat detectVolumeFormat(const std::string& path) {
  if (!std::filesystem::exists(path)) throw Error(path + ": no such file or directory");
  if (std::filesystem::is_directory(path)) return VolumeFormat::DICOM;
  const std::string h = head(path, 348);
  if (h.rfind("NRRD000", 0) == 0) return VolumeFormat::NRRD;
  if (isNifti(h)) return VolumeFormat::NIFTI;
  if (hasDicomMagic(path)) return VolumeFormat::DICOM;
  std::string name = std::filesystem::path(path).filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (endsWith(name, ".nrrd") || endsWith(name, ".nhdr")) return VolumeFormat::NRRD;
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz") || endsWith(name, ".hdr")) return VolumeFormat::NIFTI;
  if (endsWith(name, ".dcm") || endsWith(name, ".dicom") || endsWith(name, ".ima")) return VolumeFormat::DICOM;
  return VolumeFormat::RAW;
}

Volume loadVolume(const VolumeLoadOptions& options, const ProgressCallback& progress) {
  const std::string& file = options.fileName;
  if (file.empty()) throw Error("loadVolume: no file name given");
  if (options.bitsUsed < 0 || options.bitsUsed > 16)
    throw Error(file + ": bitsUsed " + std::to_string(options.bitsUsed) + " is outside [0, 16] (0 = from the data)");
  VolumeFormat format = options.format;
  if (format == VolumeFormat::AUTO) {
    format = detectVolumeFormat(file);
    const auto& d = options.dimensions;
    if (format == VolumeFormat::RAW && d[0] == 0 && d[1] == 0 && d[2] == 0)
      throw Error(file + ": not a NRRD, NIfTI or DICOM file; reading it as RAW needs its dimensions, voxel type "
                  "and byte order");
  }
  reportProgress(file, progress, 0.0f);
  Volume vol;
  switch (format) {
  case VolumeFormat::RAW: vol = readRawVolume(options, progress); break;
  case VolumeFormat::NRRD: vol = readNrrdVolume(file, options.bitsUsed, progress); break;
  case VolumeFormat::NIFTI: vol = readNiftiVolume(file, options.bitsUsed, progress); break;
  case VolumeFormat::DICOM: vol = readDicomVolume(file, options.bitsUsed, progress); break;
  case VolumeFormat::AUTO: break;
  }
  reportProgress(file, progress, 1.0f);
  return vol;
}

} // namespace shapetf
