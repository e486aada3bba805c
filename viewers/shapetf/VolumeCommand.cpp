#include "Command.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/Histogram.h>
#include <ShapeTF/io/VolumeLoader.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>

namespace shapetf::cli {
namespace {

const char* kVolumeHelp =
    "usage: shapetf volume (FILE | --phantom SIZE) [RAW OPTIONS] [--bits N] [--histogram BINS]\n"
    "                      [--voxel X,Y,Z]...\n"
    "\n"
    "Loads a volume as SoLoadRaw does and prints its format, dimensions, spacing (mm), value range,\n"
    "unit, 16-bit storage mapping, patient orientation (LPS unit vectors of the i, j, k axes and the\n"
    "position of voxel 0 0 0) and load time. FILE is a RAW/raw.gz, NRRD (.nrrd/.nhdr), NIfTI-1\n"
    "(.nii/.nii.gz) file or a DICOM file or directory; --phantom SIZE builds the CTA head phantom.\n"
    "  --format F        auto (default), raw, nrrd, nifti, dicom\n"
    "  --type T          raw voxel type: uint8, int8, uint16 (default), int16, int32, float\n"
    "  --dims X,Y,Z      raw dimensions\n"
    "  --spacing X,Y,Z   raw voxel size in mm (default 1,1,1)\n"
    "  --endian E        raw byte order: little (default) or big\n"
    "  --header BYTES    raw header size (default 0)\n"
    "  --slope S, --intercept I   raw rescale to data values (default 1, 0)\n"
    "  --bits N          bits used, 1..16 (default: from the data)\n"
    "  --histogram BINS  also print BINS counts over the value range\n"
    "  --voxel X,Y,Z     also print the data value of this voxel (may repeat)\n"
    "Exit 0 when the volume loads, 2 with the loader's message when it does not.\n";

double number(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || text.empty()) throw UsageError{option + " \"" + text + "\" is not a number"};
  return v;
}

long integer(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (v != static_cast<double>(static_cast<long>(v))) throw UsageError{option + " \"" + text + "\" is not a whole number"};
  return static_cast<long>(v);
}

std::array<double, 3> triple(const std::string& option, const std::string& text) {
  std::array<double, 3> out{};
  std::istringstream in(text);
  std::string part;
  int n = 0;
  while (std::getline(in, part, ',')) {
    if (n == 3) throw UsageError{option + " \"" + text + "\" needs three values X,Y,Z"};
    out[n++] = number(option, part);
  }
  if (n != 3) throw UsageError{option + " \"" + text + "\" needs three values X,Y,Z"};
  return out;
}

} // namespace

int runVolume(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kVolumeHelp, stdout);
    return kExitOk;
  }
  static const std::map<std::string, VolumeFormat> formats = {
      {"auto", VolumeFormat::AUTO}, {"raw", VolumeFormat::RAW}, {"nrrd", VolumeFormat::NRRD},
      {"nifti", VolumeFormat::NIFTI}, {"dicom", VolumeFormat::DICOM}};
  static const std::map<std::string, VoxelType> types = {
      {"uint8", VoxelType::UNSIGNED_BYTE}, {"int8", VoxelType::SIGNED_BYTE}, {"uint16", VoxelType::UNSIGNED_SHORT},
      {"int16", VoxelType::SHORT}, {"int32", VoxelType::INT}, {"float", VoxelType::FLOAT}};
  VolumeLoadOptions o;
  int phantom = 0, bins = 0;
  std::vector<std::array<double, 3>> voxels;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-') {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      const std::string& v = args[++i];
      if (a == "--phantom") phantom = static_cast<int>(integer(a, v));
      else if (a == "--format") {
        if (!formats.count(v)) throw UsageError{"--format \"" + v + "\" is not auto, raw, nrrd, nifti or dicom"};
        o.format = formats.at(v);
      } else if (a == "--type") {
        if (!types.count(v)) throw UsageError{"--type \"" + v + "\" is not uint8, int8, uint16, int16, int32 or float"};
        o.voxelType = types.at(v);
      } else if (a == "--dims") {
        const auto d = triple(a, v);
        for (int k = 0; k < 3; ++k) o.dimensions[k] = static_cast<std::int64_t>(d[k]);
      } else if (a == "--spacing") {
        const auto s = triple(a, v);
        for (int k = 0; k < 3; ++k) o.spacing[k] = static_cast<float>(s[k]);
      } else if (a == "--endian") {
        if (v != "little" && v != "big") throw UsageError{"--endian \"" + v + "\" is not little or big"};
        o.byteOrder = v == "big" ? ByteOrder::BIG : ByteOrder::LITTLE;
      } else if (a == "--header") o.headerSize = integer(a, v);
      else if (a == "--slope") o.rescaleSlope = static_cast<float>(number(a, v));
      else if (a == "--intercept") o.rescaleIntercept = static_cast<float>(number(a, v));
      else if (a == "--bits") o.bitsUsed = static_cast<int>(integer(a, v));
      else if (a == "--histogram") bins = static_cast<int>(integer(a, v));
      else if (a == "--voxel") voxels.push_back(triple(a, v));
      else throw UsageError{"unknown option \"" + a + "\" (see shapetf volume --help)"};
    } else if (o.fileName.empty()) {
      o.fileName = a;
    } else {
      throw UsageError{"one volume only, got \"" + o.fileName + "\" and \"" + a + "\""};
    }
  }
  if (o.fileName.empty() == (phantom == 0))
    throw UsageError{"give either a FILE or --phantom SIZE (see shapetf volume --help)"};

  Volume v;
  const auto t0 = std::chrono::steady_clock::now();
  std::string format = "PHANTOM";
  try {
    if (phantom) {
      v = makeHeadPhantom(phantom);
    } else {
      format = volumeFormatName(o.format == VolumeFormat::AUTO ? detectVolumeFormat(o.fileName) : o.format);
      v = loadVolume(o);
    }
  } catch (const Error& e) {
    throw UsageError{e.what()};
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("file: %s\nformat: %s\n", phantom ? "(phantom)" : o.fileName.c_str(), format.c_str());
  std::printf("dimensions: %d %d %d\nspacing: %.9g %.9g %.9g mm\n", v.dims[0], v.dims[1], v.dims[2], v.spacing[0],
              v.spacing[1], v.spacing[2]);
  std::printf("values: %.9g .. %.9g%s%s\n", v.minValue, v.maxValue, v.unit.empty() ? "" : " ", v.unit.c_str());
  std::printf("storage: value = %.9g + %.9g * stored, bitsUsed %d\n", v.valueOffset, v.valueScale, v.bitsUsed);
  const auto& d = v.direction;
  std::printf("orientation (LPS): i %.6g %.6g %.6g, j %.6g %.6g %.6g, k %.6g %.6g %.6g; origin %.9g %.9g %.9g mm\n",
              d[0][0] + 0.0f, d[0][1] + 0.0f, d[0][2] + 0.0f, d[1][0] + 0.0f, d[1][1] + 0.0f, d[1][2] + 0.0f,
              d[2][0] + 0.0f, d[2][1] + 0.0f, d[2][2] + 0.0f, v.origin[0] + 0.0f, v.origin[1] + 0.0f, v.origin[2] + 0.0f); // no "-0"
  std::printf("load time: %.1f ms\n", ms);
  for (const auto& p : voxels) {
    const int x = static_cast<int>(p[0]), y = static_cast<int>(p[1]), z = static_cast<int>(p[2]);
    if (x < 0 || y < 0 || z < 0 || x >= v.dims[0] || y >= v.dims[1] || z >= v.dims[2])
      throw UsageError{"--voxel " + std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(z) +
                       " is outside the volume"};
    std::printf("voxel %d %d %d: %.9g\n", x, y, z, v.valueAt(x, y, z));
  }
  if (bins) {
    Histogram h;
    try {
      h = computeHistogram(v, bins);
    } catch (const Error& e) {
      throw UsageError{std::string("--histogram: ") + e.what()};
    }
    std::printf("histogram: %d bins over %.9g .. %.9g\n", bins, h.lo, h.hi);
    for (std::size_t b = 0; b < h.counts.size(); ++b) std::printf("%s%.0f", b ? " " : "", h.counts[b]);
    std::printf("\n");
  }
  return kExitOk;
}

} // namespace shapetf::cli
