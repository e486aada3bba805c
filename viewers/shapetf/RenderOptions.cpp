#include "RenderOptions.h"

#include "Command.h"

#include <ShapeTF/core/HeadPhantom.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>
#include <utility>

namespace shapetf::cli {

const char* renderHelp() {
  return
    "usage: shapetf render [--volume FILE | --phantom] [--tf TF.iv | --network NET.iv] -o OUT.png\n"
    "                      [--size WxH] [--slices N] [--mode alpha|mip|aip] [--view AZIMUTH,ELEVATION]\n"
    "                      [--texture 3d|2d] [--shading] [--phantom-size N] [--phantom-psf F] [--full-head]\n"
    "                      [--classification post|preintegrated]\n"
    "                      [--raw-dims XxYxZ --raw-type TYPE [--raw-spacing SX,SY,SZ]]\n"
    "                      [--renderer slices|raycast] [--sample-distance D] [--backend auto|gpu|cpu]\n"
    "                      [--interpolation linear|cubic]\n"
    "\n"
    "Renders a volume offscreen (no display needed) with SoVolumeSlicer and writes a PNG.\n"
    "  --volume FILE     NRRD, NIfTI-1, a DICOM file or series directory (format detected), or a\n"
    "                    headerless raw / raw.gz file described by --raw-dims and --raw-type\n"
    "  --raw-dims XxYxZ  voxels of a raw file; --raw-type uint8, int8, uint16 (default), int16,\n"
    "                    int32 or float32 (little endian); --raw-spacing in mm (default 1,1,1)\n"
    "  --phantom         the procedural CTA head phantom (the default without --volume)\n"
    "  --phantom-size N  phantom voxels per axis, 8..512 (default 128)\n"
    "  --phantom-psf F   the phantom's point spread, FWHM in voxels, 0..4 (default 1; 256 with 2:\n"
    "                    the same spread in mm, without 128^3's voxel-grid rings at the skull)\n"
    "  --full-head       the phantom with its skull cap (default: a CTA's scan range, open at the top)\n"
    "  --tf TF.iv        the first SoTFParams1D of the file, through SoLUT1D and SoLut (default:\n"
    "                    the thesis CTA_1, bone and vessels in HU); or its SoTFParams2D (value x\n"
    "                    gradient magnitude): the gradient magnitude of the volume, a 2D LUT of\n"
    "                    2^bitsUsed x 256 entries, classification post unless given; the ray\n"
    "                    caster draws it with its value envelope (1D), with a warning\n"
    "  --network NET.iv  a scene with its own SoLut and SoVolumeSlicer; the camera goes in front of\n"
    "                    it, and the --volume/--phantom too unless the network has an SoLoadRaw\n"
    "                    (then its volume is rendered and framed)\n"
    "  -o OUT.png        the image (written atomically)\n"
    "  --size WxH        pixels (default 512x512)\n"
    "  --slices N        slices across the volume, 0 = from the volume resolution (default 0)\n"
    "  --mode MODE       alpha (default), mip or aip compositing\n"
    "  --view AZ,EL      camera direction in degrees (default 0,0: looking along +y, z up;\n"
    "                    azimuth turns about z, elevation raises the camera; the phantom's\n"
    "                    default is 180,60, from above and behind: the circle of Willis)\n"
    "  --view NAME       anterior, posterior, left, right, superior or inferior, in the patient frame\n"
    "                    (LPS, from the file's orientation): anterior looks at the face with the\n"
    "                    patient's left on screen right; superior and inferior have anterior up\n"
    "  --texture 3d|2d   3D-texture (default) or 2D multi-texture slicing\n"
    "  --shading         gradient Blinn-Phong shading (alpha mode, 3d only)\n"
    "  --renderer R      slices (SoVolumeSlicer, the default) or raycast (SoVolumeRaycaster); with\n"
    "                    --network it replaces the network's volume node when that is the other one\n"
    "  --sample-distance D  raycast: distance between samples in voxels (default 1)\n"
    "  --backend B       raycast: auto (CPU on a software GL such as llvmpipe), gpu or cpu\n"
    "  --classification post|preintegrated\n"
    "                    alpha mode, both renderers: one sample per slice or step, or pre-integrated\n"
    "                    slabs (default)\n"
    "  --interpolation linear|cubic\n"
    "                    both renderers: trilinear samples, or the cubic B-spline (default: cubic,\n"
    "                    without the voxel-grid rings of narrow TF bands at sharp edges; 3d only)\n"
    "With --network, --slices, --mode, --texture, --shading and --interpolation set its SoVolumeSlicer's\n"
    "fields only when given (--mode, --shading, --sample-distance, --backend, --interpolation those of\n"
    "an SoVolumeRaycaster).\n";
}

namespace {

int parseInt(const std::string& option, const std::string& text, int lo, int hi) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || v < lo || v > hi) {
    throw UsageError{option + " \"" + text + "\" is not a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]"};
  }
  return v;
}

// A number in [lo, hi] (NaN refused); `what` says its unit in the message.
float parseFloat(const std::string& option, const std::string& text, float lo, float hi, const char* what) {
  std::size_t used = 0;
  float v = 0.0f;
  try {
    v = std::stof(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || !(v >= lo && v <= hi)) {
    std::ostringstream m;
    m << option << " \"" << text << "\" is not " << what << " in [" << lo << ", " << hi << "]";
    throw UsageError{m.str()};
  }
  return v;
}

std::array<std::string, 3> splitThree(const std::string& option, const std::string& s, char sep) {
  const auto a = s.find(sep), b = a == std::string::npos ? a : s.find(sep, a + 1);
  if (a == std::string::npos || b == std::string::npos || s.find(sep, b + 1) != std::string::npos) {
    throw UsageError{option + " \"" + s + "\" needs three values separated by '" + std::string(1, sep) + "'"};
  }
  return {{s.substr(0, a), s.substr(a + 1, b - a - 1), s.substr(b + 1)}};
}

} // namespace

RenderOptions parseRenderOptions(const std::vector<std::string>& args) {
  RenderOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--volume") o.volume = value();
    else if (a == "--phantom") o.phantom = true;
    else if (a == "--full-head") o.fullHead = true;
    else if (a == "--phantom-size") o.phantomSize = parseInt(a, value(), kHeadPhantomMinSize, kHeadPhantomMaxSize);
    else if (a == "--phantom-psf") o.phantomPsf = parseFloat(a, value(), 0.0f, 4.0f, "a FWHM in voxels");
    else if (a == "--tf") o.tf = value();
    else if (a == "--network") o.network = value();
    else if (a == "-o" || a == "--output") o.output = value();
    else if (a == "--slices") {
      o.slices = parseInt(a, value(), 0, 8192);
      o.slicesGiven = true;
    } else if (a == "--mode") {
      o.mode = value();
      o.modeGiven = true;
    } else if (a == "--texture") {
      o.texture = value();
      o.textureGiven = true;
    }
    else if (a == "--shading") o.shading = true;
    else if (a == "--renderer") {
      o.renderer = value();
      o.rendererGiven = true;
    } else if (a == "--backend") {
      o.backend = value();
      o.backendGiven = true;
    } else if (a == "--sample-distance") {
      o.sampleDistance = parseFloat(a, value(), 0.05f, 16.0f, "a number of voxels");
      o.sampleDistanceGiven = true;
    }
    else if (a == "--classification") {
      o.classification = value();
      o.classificationGiven = true;
    }
    else if (a == "--interpolation") {
      o.interpolation = value();
      o.interpolationGiven = true;
    }
    else if (a == "--raw-type") o.rawType = value();
    else if (a == "--raw-dims") {
      const auto parts = splitThree(a, value(), 'x');
      for (std::size_t k = 0; k < 3; ++k) o.rawDims[k] = parseInt(a, parts[k], 1, 65536);
    } else if (a == "--raw-spacing") {
      const auto parts = splitThree(a, value(), ',');
      for (std::size_t k = 0; k < 3; ++k) {
        std::size_t used = 0;
        float v = 0.0f;
        try {
          v = std::stof(parts[k], &used);
        } catch (...) {
          used = 0;
        }
        if (used != parts[k].size() || !std::isfinite(v) || !(v > 0.0f)) {
          throw UsageError{a + " \"" + parts[k] + "\" is not a positive spacing in mm"};
        }
        o.rawSpacing[k] = v;
      }
    }
    else if (a == "--size") {
      const std::string& s = value();
      const auto x = s.find('x');
      if (x == std::string::npos) throw UsageError{"--size \"" + s + "\" is not WxH"};
      o.width = parseInt("--size width", s.substr(0, x), 1, 8192);
      o.height = parseInt("--size height", s.substr(x + 1), 1, 8192);
    } else if (a == "--view") {
      const std::string& s = value();
      o.viewGiven = true;
      // Patient views in LPS (see OrbitCamera.h for azimuth and elevation).
      static const std::pair<const char*, std::array<float, 2>> kViews[] = {
          {"anterior", {{0, 0}}}, {"posterior", {{180, 0}}}, {"left", {{-90, 0}}},
          {"right", {{90, 0}}},   {"superior", {{180, 90}}}, {"inferior", {{180, -90}}}};
      const auto named = std::find_if(std::begin(kViews), std::end(kViews), [&](const auto& v) { return s == v.first; });
      if (named != std::end(kViews)) {
        o.azimuth = named->second[0];
        o.elevation = named->second[1];
        continue;
      }
      const auto comma = s.find(',');
      std::size_t u1 = 0, u2 = 0;
      try {
        if (comma == std::string::npos) throw 0;
        o.azimuth = std::stof(s.substr(0, comma), &u1);
        o.elevation = std::stof(s.substr(comma + 1), &u2);
      } catch (...) {
        u1 = 0;
      }
      if (comma == std::string::npos || u1 != comma || u2 != s.size() - comma - 1 || !std::isfinite(o.azimuth) ||
          !std::isfinite(o.elevation))
        throw UsageError{"--view \"" + s + "\" is not AZIMUTH,ELEVATION in degrees or anterior, posterior, left, right, "
                         "superior, inferior"};
    } else {
      throw UsageError{"unknown argument \"" + a + "\" (see shapetf render --help)"};
    }
  }
  if (o.output.empty()) throw UsageError{"no output file: give -o OUT.png"};
  if (!o.volume.empty() && o.phantom) throw UsageError{"--volume and --phantom exclude each other"};
  if (!o.tf.empty() && !o.network.empty()) throw UsageError{"--tf and --network exclude each other (put the TF in the network)"};
  if (o.mode != "alpha" && o.mode != "mip" && o.mode != "aip") throw UsageError{"--mode \"" + o.mode + "\" is not alpha, mip or aip"};
  if (o.texture != "3d" && o.texture != "2d") throw UsageError{"--texture \"" + o.texture + "\" is not 3d or 2d"};
  if (o.renderer != "slices" && o.renderer != "raycast") throw UsageError{"--renderer \"" + o.renderer + "\" is not slices or raycast"};
  if (o.backend != "auto" && o.backend != "gpu" && o.backend != "cpu") throw UsageError{"--backend \"" + o.backend + "\" is not auto, gpu or cpu"};
  if (o.interpolation != "linear" && o.interpolation != "cubic")
    throw UsageError{"--interpolation \"" + o.interpolation + "\" is not linear or cubic"};
  if (o.classification != "post" && o.classification != "preintegrated")
    throw UsageError{"--classification \"" + o.classification + "\" is not post or preintegrated"};
  return o;
}

} // namespace shapetf::cli
