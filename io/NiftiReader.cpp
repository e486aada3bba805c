#include <ShapeTF/io/NiftiReader.h>

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/VolumeGeometry.h>
#include <ShapeTF/io/VoxelConversion.h>
#include <ShapeTF/io/VoxelFile.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

namespace shapetf {
namespace {

constexpr int kHeaderSize = 348;

struct GzClose {
  void operator()(gzFile_s* f) const { gzclose(f); }
};

// The first 348 bytes, decompressed when the file is gzip (zlib reads plain files as they are).
std::vector<unsigned char> readHeaderBytes(const std::string& file) {
  std::unique_ptr<gzFile_s, GzClose> f(gzopen(file.c_str(), "rb"));
  if (!f) throw Error(file + ": cannot open the file");
  std::vector<unsigned char> h(kHeaderSize);
  const int got = gzread(f.get(), h.data(), kHeaderSize);
  if (got < 0) throw Error(file + ": corrupt gzip data in the header");
  if (got < kHeaderSize)
    throw Error(file + ": truncated: the NIfTI header needs 348 bytes, the file has " + std::to_string(got));
  return h;
}

class Fields {
public:
  Fields(const std::vector<unsigned char>& b, bool swap) : b_(b), swap_(swap) {}
  template <typename T> T get(int offset) const {
    unsigned char tmp[sizeof(T)];
    std::memcpy(tmp, b_.data() + offset, sizeof(T));
    if (swap_) std::reverse(tmp, tmp + sizeof(T));
    T v;
    std::memcpy(&v, tmp, sizeof(T));
    return v;
  }

private:
  const std::vector<unsigned char>& b_;
  bool swap_;
};

VoxelType niftiType(const std::string& file, int datatype) {
  switch (datatype) {
  case 2: return VoxelType::UNSIGNED_BYTE;
  case 4: return VoxelType::SHORT;
  case 8: return VoxelType::INT;
  case 16: return VoxelType::FLOAT;
  case 256: return VoxelType::SIGNED_BYTE;
  case 512: return VoxelType::UNSIGNED_SHORT;
  default: break;
  }
  const char* name = datatype == 64 ? "FLOAT64" : datatype == 768 ? "UINT32" : datatype == 1024 ? "INT64"
                   : datatype == 1280 ? "UINT64" : datatype == 128 ? "RGB24" : datatype == 2304 ? "RGBA32"
                   : datatype == 32 ? "COMPLEX64" : "unknown";
  throw Error(file + ": NIfTI datatype " + std::to_string(datatype) + " (" + name +
              ") is not supported (UINT8, INT8, UINT16, INT16, INT32, FLOAT32 are)");
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The image file of a .hdr/.img pair: X.img or X.img.gz beside X.hdr(.gz).
std::string pairedImage(const std::string& file) {
  std::string base = file;
  if (endsWith(base, ".gz")) base.resize(base.size() - 3);
  if (endsWith(base, ".hdr")) base.resize(base.size() - 4);
  for (const char* ext : {".img", ".img.gz"})
    if (std::filesystem::is_regular_file(base + ext)) return base + ext;
  throw Error(file + ": two-file NIfTI (magic ni1) but no " + base + ".img or .img.gz beside it");
}

// The patient orientation: sform when sform_code > 0, else qform when qform_code > 0, else none.
// NIfTI's frame is RAS, ShapeTF's LPS: x and y change sign.
void readOrientation(const std::string& file, const Fields& f, Volume& vol) {
  const int qcode = f.get<std::int16_t>(252), scode = f.get<std::int16_t>(254);
  std::array<std::array<double, 3>, 3> axes{};
  std::array<double, 3> origin{};
  if (scode > 0) {
    for (int r = 0; r < 3; ++r) {
      for (int a = 0; a < 3; ++a) axes[a][r] = f.get<float>(280 + 16 * r + 4 * a);
      origin[r] = f.get<float>(280 + 16 * r + 12);
    }
  } else if (qcode > 0) {
    double b = f.get<float>(256), c = f.get<float>(260), d = f.get<float>(264);
    if (!std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d))
      throw Error(file + ": qform quaternion (quatern_b, c, d) is not finite");
    const double sum = b * b + c * c + d * d;
    double a = 0.0;
    if (sum < 1.0) {
      a = std::sqrt(1.0 - sum);
    } else {
      // A 180 degree rotation: b, c, d alone, made unit length.
      const double norm = std::sqrt(sum);
      b /= norm;
      c /= norm;
      d /= norm;
    }
    const double qfac = f.get<float>(76) < 0.0f ? -1.0 : 1.0;
    const double r[3][3] = {{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                            {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                            {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
    for (int ax = 0; ax < 3; ++ax)
      for (int row = 0; row < 3; ++row) axes[ax][row] = r[row][ax] * (ax == 2 ? qfac : 1.0);
    for (int i = 0; i < 3; ++i) origin[i] = f.get<float>(268 + 4 * i);
  } else {
    return;
  }
  for (auto& axis : axes) {
    axis[0] = -axis[0];
    axis[1] = -axis[1];
  }
  origin[0] = -origin[0];
  origin[1] = -origin[1];
  setVolumeOrientation(vol, axes, origin, file + (scode > 0 ? ": sform (srow_x, srow_y, srow_z)" : ": qform"));
}

} // namespace

Volume readNiftiVolume(const std::string& file, int bitsUsed, const ProgressCallback& progress) {
  if (!std::filesystem::is_regular_file(file)) throw Error(file + ": no such file");
  const std::vector<unsigned char> bytes = readHeaderBytes(file);
  std::int32_t sizeofHdr = 0;
  std::memcpy(&sizeofHdr, bytes.data(), 4);
  bool swap = false;
  if (sizeofHdr != kHeaderSize) {
    std::int32_t swapped = 0;
    unsigned char t[4] = {bytes[3], bytes[2], bytes[1], bytes[0]};
    std::memcpy(&swapped, t, 4);
    if (swapped == kHeaderSize) swap = true;
    else if (sizeofHdr == 540 || swapped == 540) throw Error(file + ": NIfTI-2 is not supported (NIfTI-1 is)");
    else throw Error(file + ": not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeofHdr) + ", not 348)");
  }
  const bool single = std::memcmp(bytes.data() + 344, "n+1\0", 4) == 0;
  const bool pair = std::memcmp(bytes.data() + 344, "ni1\0", 4) == 0;
  if (!single && !pair) throw Error(file + ": no NIfTI-1 magic (\"n+1\" or \"ni1\"); Analyze 7.5 is not supported");
  const Fields f(bytes, swap);
  const int ndim = f.get<std::int16_t>(40);
  if (ndim < 1 || ndim > 7) throw Error(file + ": dim[0] = " + std::to_string(ndim) + " is outside [1, 7]");
  std::array<std::int64_t, 3> dims{{1, 1, 1}};
  for (int d = 1; d <= ndim; ++d) {
    const std::int64_t n = f.get<std::int16_t>(40 + 2 * d);
    if (d <= 3) dims[d - 1] = n;
    else if (n != 1)
      throw Error(file + ": dim[" + std::to_string(d) + "] = " + std::to_string(n) +
                  ": only 3D volumes are supported (no time series or vectors)");
  }
  checkVolumeDimensions(file, dims);
  const VoxelType type = niftiType(file, f.get<std::int16_t>(70));
  const float voxOffset = f.get<float>(108);
  if (!std::isfinite(voxOffset) || voxOffset < 0.0f || voxOffset > 1e12f || (single && voxOffset < 348.0f))
    throw Error(file + ": vox_offset " + std::to_string(voxOffset) + " is invalid");
  float slope = f.get<float>(112), inter = f.get<float>(116);
  if (!std::isfinite(slope) || slope == 0.0f) {
    slope = 1.0f;
    inter = 0.0f;
  }
  if (!std::isfinite(inter)) inter = 0.0f;
  if (slope < 0.0f)
    throw Error(file + ": scl_slope " + std::to_string(slope) + " is negative, which is not supported");

  Volume vol;
  vol.dims = {{static_cast<int>(dims[0]), static_cast<int>(dims[1]), static_cast<int>(dims[2])}};
  for (int d = 0; d < 3; ++d) vol.spacing[d] = d < ndim ? std::fabs(f.get<float>(80 + 4 * d)) : 1.0f;
  checkVolumeSpacing(file, vol.spacing);
  readOrientation(file, f, vol);

  const std::string dataFile = single ? file : pairedImage(file);
  const bool gzip = isGzipFile(dataFile);
  const std::size_t count = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  const std::size_t size = static_cast<std::size_t>(voxelTypeSize(type));
  const auto skip = static_cast<std::int64_t>(voxOffset);
  checkVoxelFileSize(dataFile, gzip, skip, count * size);
  std::vector<unsigned char> data(count * size);
  readVoxelFile(dataFile, gzip, skip, data.size(), data.data(), progress, 0.0f, 0.7f);
  samplesToVolume(file, {data.data(), count, type, swap == (nativeByteOrder() == ByteOrder::LITTLE) ? ByteOrder::BIG : ByteOrder::LITTLE},
                  slope, inter, bitsUsed, vol, progress, 0.7f, 1.0f);
  return vol;
}

} // namespace shapetf
