#include <ShapeTF/io/DicomReader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/io/DicomPreflight.h>
#include <ShapeTF/io/VoxelConversion.h>

#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmSequenceOfFragments.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>
#include <gdcmUIDs.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

namespace shapetf {
namespace {

struct SliceInfo {
  std::string file;
  std::string series;
  std::string modality;
  std::string syntax;
  std::vector<double> position;    // ImagePositionPatient, empty when absent
  std::vector<double> orientation; // ImageOrientationPatient, empty when absent
  double instance = 0.0;
  double thickness = 0.0;
  double along = 0.0; // position along the normal
};

std::vector<double> numbers(const std::string& s) {
  std::vector<double> out;
  std::string t = s;
  std::replace(t.begin(), t.end(), '\\', ' ');
  std::istringstream in(t);
  for (double v; in >> v;) out.push_back(v);
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n\0") - b + 1);
}

// Reads the header up to the pixel data; false when the file is not a DICOM image.
bool readInfo(const std::string& file, SliceInfo& info) {
  if (!checkDicomStructure(file)) return false; // GDCM aborts on some broken files: see DicomPreflight.h
  gdcm::Reader reader;
  reader.SetFileName(file.c_str());
  if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010))) return false;
  const gdcm::DataSet& ds = reader.GetFile().GetDataSet();
  if (!ds.FindDataElement(gdcm::Tag(0x0028, 0x0010))) return false; // no Rows: not an image
  gdcm::StringFilter sf;
  sf.SetFile(reader.GetFile());
  const auto get = [&](std::uint16_t g, std::uint16_t e) {
    const gdcm::Tag t(g, e);
    return ds.FindDataElement(t) ? trim(sf.ToString(t)) : std::string();
  };
  info.file = file;
  info.series = get(0x0020, 0x000e);
  info.modality = get(0x0008, 0x0060);
  info.position = numbers(get(0x0020, 0x0032));
  info.orientation = numbers(get(0x0020, 0x0037));
  const auto inst = numbers(get(0x0020, 0x0013));
  info.instance = inst.empty() ? 0.0 : inst[0];
  const auto thick = numbers(get(0x0018, 0x0050));
  info.thickness = thick.empty() ? 0.0 : thick[0];
  // The pixel module is checked before GDCM's image reader sees it: GDCM asserts (aborts) on some
  // values, e.g. more than 4 samples per pixel.
  const auto value = [&](std::uint16_t e) {
    const auto v = numbers(get(0x0028, e));
    return v.empty() ? -1.0 : v[0];
  };
  const double spp = value(0x0002), allocated = value(0x0100), stored = value(0x0101), high = value(0x0102),
               representation = value(0x0103);
  if (spp != -1.0 && spp != 1.0)
    throw Error(file + ": SamplesPerPixel " + std::to_string(static_cast<long>(spp)) +
                ": only grey images (1 sample per pixel) are supported");
  if (allocated != -1.0 && allocated != 8.0 && allocated != 16.0 && allocated != 32.0)
    throw Error(file + ": BitsAllocated " + std::to_string(static_cast<long>(allocated)) + " is not 8, 16 or 32");
  const double bits = allocated == -1.0 ? 16.0 : allocated;
  if (stored != -1.0 && (stored < 1.0 || stored > bits))
    throw Error(file + ": BitsStored " + std::to_string(static_cast<long>(stored)) + " does not fit BitsAllocated");
  if (high != -1.0 && (high < 0.0 || high >= bits))
    throw Error(file + ": HighBit " + std::to_string(static_cast<long>(high)) + " does not fit BitsAllocated");
  if (representation != -1.0 && representation != 0.0 && representation != 1.0)
    throw Error(file + ": PixelRepresentation " + std::to_string(static_cast<long>(representation)) + " is not 0 or 1");
  const gdcm::TransferSyntax& ts = reader.GetFile().GetHeader().GetDataSetTransferSyntax();
  const gdcm::DataElement& tsElement = reader.GetFile().GetHeader().GetDataElement(gdcm::Tag(0x0002, 0x0010));
  const gdcm::ByteValue* tsValue = tsElement.GetByteValue();
  const std::string uid = tsValue ? trim(std::string(tsValue->GetPointer(), tsValue->GetLength()).c_str())
                                  : std::string(ts.IsValid() ? ts.GetString() : "unknown");
  gdcm::UIDs names;
  info.syntax = names.SetFromUID(uid.c_str()) && names.GetName() ? uid + " " + names.GetName() : uid;
  return true;
}

std::vector<std::string> listFiles(const std::string& path) {
  std::vector<std::string> files;
  if (std::filesystem::is_directory(path)) {
    for (const auto& e : std::filesystem::directory_iterator(path))
      if (e.is_regular_file()) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
  } else {
    files.push_back(path);
  }
  return files;
}

std::array<double, 3> normalOf(const std::vector<double>& o) {
  return {{o[1] * o[5] - o[2] * o[4], o[2] * o[3] - o[0] * o[5], o[0] * o[4] - o[1] * o[3]}};
}

// Orders the slices and returns the z spacing.
double orderSlices(const std::string& path, std::vector<SliceInfo>& slices) {
  const SliceInfo& first = slices.front();
  if (slices.size() == 1) return first.thickness > 0.0 ? first.thickness : 1.0;
  const bool positioned = std::all_of(slices.begin(), slices.end(), [](const SliceInfo& s) {
    return s.position.size() == 3 && s.orientation.size() == 6;
  });
  if (positioned) {
    for (const SliceInfo& s : slices)
      for (int i = 0; i < 6; ++i)
        if (std::fabs(s.orientation[i] - first.orientation[i]) > 1e-4)
          throw Error(path + ": slices " + first.file + " and " + s.file + " have different ImageOrientationPatient");
    const auto n = normalOf(first.orientation);
    for (SliceInfo& s : slices) {
      s.along = s.position[0] * n[0] + s.position[1] * n[1] + s.position[2] * n[2];
      if (!std::isfinite(s.along))
        throw Error(s.file + ": ImagePositionPatient/ImageOrientationPatient do not give a finite slice position");
    }
  } else {
    for (SliceInfo& s : slices) s.along = s.instance;
  }
  std::stable_sort(slices.begin(), slices.end(), [](const SliceInfo& a, const SliceInfo& b) { return a.along < b.along; });
  const double mean = (slices.back().along - slices.front().along) / static_cast<double>(slices.size() - 1);
  for (std::size_t i = 1; i < slices.size(); ++i) {
    const double step = slices[i].along - slices[i - 1].along;
    if (step <= 1e-6)
      throw Error(path + ": slices " + slices[i - 1].file + " and " + slices[i].file + " are at the same " +
                  (positioned ? "position" : "InstanceNumber (and have no ImagePositionPatient)"));
    if (std::fabs(step - mean) > 0.01 * mean + 0.01)
      throw Error(path + ": slice positions are not evenly spaced (a step of " + std::to_string(step) +
                  " mm between " + slices[i - 1].file + " and " + slices[i].file + ", the mean step is " +
                  std::to_string(mean) + " mm)");
  }
  return positioned ? mean : (first.thickness > 0.0 ? first.thickness : 1.0);
}

// DICOM is LPS already: i along the row cosines, j along the column cosines, k along their normal
// (the slices are ordered along it), the origin at the first slice's ImagePositionPatient.
void setPatientOrientation(const std::string& path, const SliceInfo& first, Volume& vol) {
  if (first.orientation.size() != 6) return;
  const auto& o = first.orientation;
  const std::array<std::array<double, 3>, 3> axes{{{{o[0], o[1], o[2]}}, {{o[3], o[4], o[5]}}, normalOf(o)}};
  std::array<double, 3> origin{};
  if (first.position.size() == 3) origin = {{first.position[0], first.position[1], first.position[2]}};
  setVolumeOrientation(vol, axes, origin, path + ": ImageOrientationPatient of " + first.file);
}

VoxelType pixelType(const std::string& file, const gdcm::PixelFormat& pf) {
  if (pf.GetSamplesPerPixel() != 1)
    throw Error(file + ": colour DICOM images (" + std::to_string(pf.GetSamplesPerPixel()) +
                " samples per pixel) are not supported");
  switch (pf.GetScalarType()) {
  case gdcm::PixelFormat::UINT8: return VoxelType::UNSIGNED_BYTE;
  case gdcm::PixelFormat::INT8: return VoxelType::SIGNED_BYTE;
  case gdcm::PixelFormat::UINT12:
  case gdcm::PixelFormat::UINT16: return VoxelType::UNSIGNED_SHORT;
  case gdcm::PixelFormat::INT12:
  case gdcm::PixelFormat::INT16: return VoxelType::SHORT;
  case gdcm::PixelFormat::INT32: return VoxelType::INT;
  case gdcm::PixelFormat::FLOAT32: return VoxelType::FLOAT;
  default: break;
  }
  throw Error(file + ": DICOM pixel format " + pf.GetScalarTypeAsString() + " is not supported");
}

// Keeps only the BitsStored low bits of 16-bit samples, sign-extending signed ones.
void maskStoredBits(unsigned char* data, std::size_t count, const gdcm::PixelFormat& pf) {
  const int stored = pf.GetBitsStored();
  if (pf.GetBitsAllocated() != 16 || stored >= 16 || stored <= 0) return;
  const std::uint16_t mask = static_cast<std::uint16_t>((1u << stored) - 1u);
  const std::uint16_t sign = static_cast<std::uint16_t>(1u << (stored - 1));
  for (std::size_t i = 0; i < count; ++i) {
    std::uint16_t v;
    std::memcpy(&v, data + 2 * i, 2);
    v &= mask;
    if (pf.GetPixelRepresentation() == 1 && (v & sign)) v = static_cast<std::uint16_t>(v | ~mask);
    std::memcpy(data + 2 * i, &v, 2);
  }
}

} // namespace

namespace {
Volume readSeries(const std::string& path, int bitsUsed, const ProgressCallback& progress);
// The pixel data must be able to hold the image its header claims: native data at least as many
// bytes, compressed data at least 1/65536 of them (far beyond any real compression ratio). A header
// claiming gigabytes over a few stored bytes is refused before anything is allocated for it.
void checkPixelDataSize(const std::string& file, const gdcm::Image& img, std::size_t needed) {
  const gdcm::DataElement& de = img.GetDataElement();
  std::uint64_t have = 0;
  if (const gdcm::ByteValue* bv = de.GetByteValue()) have = bv->GetLength();
  else if (const gdcm::SequenceOfFragments* sf = de.GetSequenceOfFragments()) have = 65536ull * sf->ComputeByteLength();
  if (have < needed)
    throw Error(file + ": the pixel data (" + std::to_string(have) + " bytes" +
                (de.GetByteValue() ? "" : " as decoded at most") + ") cannot hold the " + std::to_string(needed) +
                " bytes that Rows, Columns and the pixel format say (truncated?)");
}

} // namespace

bool hasDicomMagic(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  char buf[132] = {};
  in.read(buf, sizeof buf);
  return in.gcount() == 132 && std::memcmp(buf + 128, "DICM", 4) == 0;
}

Volume readDicomVolume(const std::string& path, int bitsUsed, const ProgressCallback& progress) {
  // GDCM reports most problems by return values, but some of its code throws: those become our
  // error type too.
  try {
    return readSeries(path, bitsUsed, progress);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(path + ": GDCM failed: " + e.what());
  }
}

namespace {

Volume readSeries(const std::string& path, int bitsUsed, const ProgressCallback& progress) {  if (!std::filesystem::exists(path)) throw Error(path + ": no such file or directory");
  std::vector<SliceInfo> slices;
  const std::vector<std::string> files = listFiles(path);
  for (std::size_t k = 0; k < files.size(); ++k) {
    SliceInfo info;
    if (readInfo(files[k], info)) slices.push_back(std::move(info));
    // The header scan of a long series takes a while too: it reports, so that a cancel stops it.
    reportProgress(path, progress, 0.05f * static_cast<float>(k + 1) / static_cast<float>(files.size()));
  }
  if (slices.empty())
    throw Error(path + ": no DICOM image found (no file with the \"DICM\" preamble of a DICOM Part 10 file and an "
                "image in it)");
  for (const SliceInfo& s : slices)
    if (s.series != slices.front().series)
      throw Error(path + ": more than one series (SeriesInstanceUID " + slices.front().series + " in " +
                  slices.front().file + ", " + s.series + " in " + s.file + "); give the directory of one series");
  reportProgress(path, progress, 0.05f);
  const double zSpacing = orderSlices(path, slices);

  Volume vol;
  std::vector<unsigned char> bytes;
  VoxelType type = VoxelType::UNSIGNED_SHORT;
  std::size_t sliceBytes = 0, sliceCount = 0;
  std::vector<std::pair<double, double>> rescale; // slope, intercept per slice
  for (std::size_t i = 0; i < slices.size(); ++i) {
    const std::string& file = slices[i].file;
    gdcm::ImageReader reader;
    reader.SetFileName(file.c_str());
    if (!reader.Read()) throw Error(file + ": GDCM cannot read the image (transfer syntax " + slices[i].syntax + ")");
    const gdcm::Image& img = reader.GetImage();
    const gdcm::PixelFormat& pf = img.GetPixelFormat();
    const std::int64_t frames = img.GetNumberOfDimensions() > 2 ? img.GetDimension(2) : 1;
    if (i == 0) {
      if (frames > 1 && slices.size() > 1)
        throw Error(file + ": a multi-frame image inside a series of several files is not supported");
      type = pixelType(file, pf);
      const std::array<std::int64_t, 3> dims{{img.GetDimension(0), img.GetDimension(1),
                                              frames > 1 ? frames : static_cast<std::int64_t>(slices.size())}};
      checkVolumeDimensions(path, dims);
      vol.dims = {{static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])}};
      vol.spacing = {{static_cast<float>(img.GetSpacing(0)), static_cast<float>(img.GetSpacing(1)),
                      static_cast<float>(frames > 1 ? img.GetSpacing(2) : zSpacing)}};
      checkVolumeSpacing(path, vol.spacing);
      sliceCount = static_cast<std::size_t>(dims[0] * dims[1] * (frames > 1 ? frames : 1));
      sliceBytes = sliceCount * voxelTypeSize(type);
      checkPixelDataSize(file, img, sliceBytes); // before the allocation
      bytes.resize(sliceBytes * slices.size());
    } else if (img.GetDimension(0) != static_cast<unsigned>(vol.dims[0]) ||
               img.GetDimension(1) != static_cast<unsigned>(vol.dims[1]) || frames != 1) {
      throw Error(file + ": " + std::to_string(img.GetDimension(0)) + " x " + std::to_string(img.GetDimension(1)) +
                  " pixels, but " + slices[0].file + " has " + std::to_string(vol.dims[0]) + " x " +
                  std::to_string(vol.dims[1]));
    } else if (pixelType(file, pf) != type) {
      throw Error(file + ": pixel format " + pf.GetScalarTypeAsString() + " differs from " + slices[0].file);
    }
    checkPixelDataSize(file, img, sliceBytes);
    if (img.GetBufferLength() != sliceBytes)
      throw Error(file + ": the pixel data has " + std::to_string(img.GetBufferLength()) + " bytes, " +
                  std::to_string(sliceBytes) + " expected");
    unsigned char* dst = bytes.data() + i * sliceBytes;
    if (!img.GetBuffer(reinterpret_cast<char*>(dst)))
      throw Error(file + ": GDCM cannot decode the pixel data (transfer syntax " + slices[i].syntax + ")");
    maskStoredBits(dst, sliceCount, pf);
    rescale.emplace_back(img.GetSlope(), img.GetIntercept());
    reportProgress(path, progress, 0.05f + 0.75f * static_cast<float>(i + 1) / static_cast<float>(slices.size()));
  }
  vol.unit = slices.front().modality == "CT" ? "HU" : "";
  setPatientOrientation(path, slices.front(), vol);
  const std::size_t count = vol.voxelCount();
  const bool sameRescale = std::all_of(rescale.begin(), rescale.end(), [&](const auto& r) { return r == rescale.front(); });
  if (sameRescale) {
    samplesToVolume(path, {bytes.data(), count, type, nativeByteOrder()}, static_cast<float>(rescale.front().first),
                    static_cast<float>(rescale.front().second), bitsUsed, vol, progress, 0.8f, 1.0f);
    return vol;
  }
  // Slices with their own rescale: convert to data values first, then store them as float data.
  std::vector<float> values(count);
  Volume one;
  for (std::size_t i = 0; i < slices.size(); ++i) {
    one.dims = {{static_cast<int>(sliceCount), 1, 1}};
    samplesToVolume(slices[i].file, {bytes.data() + i * sliceBytes, sliceCount, type, nativeByteOrder()},
                    static_cast<float>(rescale[i].first), static_cast<float>(rescale[i].second), 0, one);
    for (std::size_t j = 0; j < sliceCount; ++j) values[i * sliceCount + j] = one.valueOffset + one.valueScale * one.voxels[j];
  }
  bytes.clear();
  bytes.shrink_to_fit();
  samplesToVolume(path, {reinterpret_cast<unsigned char*>(values.data()), count, VoxelType::FLOAT, nativeByteOrder()},
                  1.0f, 0.0f, bitsUsed, vol, progress, 0.8f, 1.0f);
  return vol;
}

} // namespace
} // namespace shapetf
