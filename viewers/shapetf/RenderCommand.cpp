#include "Command.h"
#include "RenderTf2D.h"

#include <ShapeTF/core/Error.h>
#include <ShapeTF/core/HeadPhantom.h>
#include <ShapeTF/core/PngWriter.h>
#include <ShapeTF/core/SliceGeometry.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/io/VolumeLoader.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoVolumeSlicer.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>
#include <ShapeTF/render/OrbitCamera.h>

#include <Inventor/actions/SoCallbackAction.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/SoPath.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace shapetf::cli {
namespace {

const char* kRenderHelp =
    "usage: shapetf render [--volume FILE | --phantom] [--tf TF.iv | --network NET.iv] -o OUT.png\n"
    "                      [--size WxH] [--slices N] [--mode alpha|mip|aip] [--view AZIMUTH,ELEVATION]\n"
    "                      [--texture 3d|2d] [--shading] [--phantom-size N] [--full-head]\n"
    "                      [--classification post|preintegrated]\n"
    "                      [--raw-dims XxYxZ --raw-type TYPE [--raw-spacing SX,SY,SZ]]\n"
    "                      [--renderer slices|raycast] [--sample-distance D] [--backend auto|gpu|cpu]\n"
    "\n"
    "Renders a volume offscreen (no display needed) with SoVolumeSlicer and writes a PNG.\n"
    "  --volume FILE     NRRD, NIfTI-1, a DICOM file or series directory (format detected), or a\n"
    "                    headerless raw / raw.gz file described by --raw-dims and --raw-type\n"
    "  --raw-dims XxYxZ  voxels of a raw file; --raw-type uint8, int8, uint16 (default), int16,\n"
    "                    int32 or float32 (little endian); --raw-spacing in mm (default 1,1,1)\n"
    "  --phantom         the procedural CTA head phantom (the default without --volume)\n"
    "  --phantom-size N  phantom voxels per axis, 8..512 (default 128)\n"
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
    "With --network, --slices, --mode, --texture and --shading set its SoVolumeSlicer's fields\n"
    "only when given (--mode, --shading, --sample-distance, --backend those of an SoVolumeRaycaster).\n";

// The thesis's CTA_1 (iv/tf/cta_01.iv), built in so that render works without a TF file.
const char* kDefaultTf = R"(#Inventor V2.1 ascii
SoTFParams1D {
  trapezoids [
    SoTrapezoid { lowerLeft 0.4662 lowerRight 1 upperLeft 0.5451 upperRight 1 height 1 isSimple TRUE
                  colors [ 0 0 0, 0.5 0.5 0.5, 1 1 1, 1 1 1, 1 1 1, 1 1 1 ] },
    SoTrapezoid { lowerLeft 0.2801 lowerRight 0.3051 upperLeft 0.2894 upperRight 0.3005 height 0.2274
                  isSimple FALSE colors [ 0 0 0, 0.5 0 0, 1 0 0, 1 0 0, 0.5 0 0, 0 0 0 ] }
  ]
  dataRange -1024 3072
  bitsUsed 12
  units HOUNSFIELD
}
)";

// Gradient rows of the 2D LUT of a --tf 2D file (SoLUT2D's default, about 4 HU/mm a row over
// 0 .. 1000 HU/mm).
constexpr int kTf2DGradientEntries = 256;

struct VolumeSource {
  std::shared_ptr<const Volume> volume;
};

void setVolume(void* data, SoAction* action) {
  if (!action->isOfType(SoGLRenderAction::getClassTypeId()) && !action->isOfType(SoGetBoundingBoxAction::getClassTypeId()) &&
      !action->isOfType(SoCallbackAction::getClassTypeId()))
    return;
  SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), static_cast<VolumeSource*>(data)->volume, 1);
}

// Coin warns on every offscreen context that it has no GLX context to ask about direct rendering;
// under EGL that is expected, so only that message is dropped.
void printCoinMessage(const SoError* error, void*) {
  const SbString text = error->getDebugString();
  if (std::string(text.getString()).find("glxglue_isdirect") != std::string::npos) return;
  std::fprintf(stderr, "%s\n", text.getString());
}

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

struct Options {
  std::string volume, tf, network, output;
  bool phantom = false;
  int phantomSize = 128;
  int width = 512, height = 512;
  int slices = 0;
  std::string mode = "alpha", texture = "3d";
  std::string classification = "preintegrated";
  bool classificationGiven = false;
  float azimuth = 0, elevation = 0;
  bool viewGiven = false, fullHead = false;
  bool shading = false;
  // Which slicer options were given (they override a --network's SoVolumeSlicer only then).
  bool slicesGiven = false, modeGiven = false, textureGiven = false;
  std::string renderer = "slices", backend = "auto";
  float sampleDistance = 1.0f;
  bool rendererGiven = false, sampleDistanceGiven = false, backendGiven = false;
  std::array<std::int64_t, 3> rawDims{{0, 0, 0}};
  std::string rawType = "uint16";
  std::array<float, 3> rawSpacing{{1.0f, 1.0f, 1.0f}};
};

std::array<std::string, 3> splitThree(const std::string& option, const std::string& s, char sep) {
  const auto a = s.find(sep), b = a == std::string::npos ? a : s.find(sep, a + 1);
  if (a == std::string::npos || b == std::string::npos || s.find(sep, b + 1) != std::string::npos) {
    throw UsageError{option + " \"" + s + "\" needs three values separated by '" + std::string(1, sep) + "'"};
  }
  return {{s.substr(0, a), s.substr(a + 1, b - a - 1), s.substr(b + 1)}};
}

Options parse(const std::vector<std::string>& args) {
  Options o;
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
      const std::string& text = value();
      std::size_t used = 0;
      try {
        o.sampleDistance = std::stof(text, &used);
      } catch (...) {
        used = 0;
      }
      if (used != text.size() || !(o.sampleDistance >= 0.05f && o.sampleDistance <= 16.0f))
        throw UsageError{"--sample-distance \"" + text + "\" is not a number of voxels in [0.05, 16]"};
      o.sampleDistanceGiven = true;
    }
    else if (a == "--classification") {
      o.classification = value();
      o.classificationGiven = true;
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
  if (o.classification != "post" && o.classification != "preintegrated")
    throw UsageError{"--classification \"" + o.classification + "\" is not post or preintegrated"};
  return o;
}

void applySlicerOptions(SoVolumeSlicer* slicer, const Options& o, bool all) {
  if (all || o.slicesGiven) slicer->numSlices = o.slices;
  if (all || o.modeGiven)
    slicer->compositing = o.mode == "mip" ? SoVolumeSlicer::MIP : (o.mode == "aip" ? SoVolumeSlicer::AIP : SoVolumeSlicer::ALPHA);
  if (all || o.textureGiven) slicer->textureMode = o.texture == "2d" ? SoVolumeSlicer::TEXTURE_2D : SoVolumeSlicer::TEXTURE_3D;
  if (all || o.shading) slicer->shading = o.shading;
  if (all || o.classificationGiven)
    slicer->classification = o.classification == "post" ? SoVolumeSlicer::POST : SoVolumeSlicer::PREINTEGRATED;
}

void applyRaycasterOptions(SoVolumeRaycaster* raycaster, const Options& o, bool all) {
  if (all || o.modeGiven)
    raycaster->compositing = o.mode == "mip" ? SoVolumeRaycaster::MIP : (o.mode == "aip" ? SoVolumeRaycaster::AIP : SoVolumeRaycaster::ALPHA);
  if (all || o.shading) raycaster->shading = o.shading;
  if (all || o.sampleDistanceGiven) raycaster->sampleDistance = o.sampleDistance;
  if (all || o.classificationGiven)
    raycaster->classification = o.classification == "post" ? SoVolumeRaycaster::POST : SoVolumeRaycaster::PREINTEGRATED;
  if (all || o.backendGiven)
    raycaster->backend = o.backend == "gpu" ? SoVolumeRaycaster::GPU : (o.backend == "cpu" ? SoVolumeRaycaster::CPU : SoVolumeRaycaster::AUTO);
}

SoNode* volumeNode(const Options& o) {
  if (o.renderer == "raycast") {
    auto* raycaster = new SoVolumeRaycaster;
    applyRaycasterOptions(raycaster, o, true);
    return raycaster;
  }
  auto* slicer = new SoVolumeSlicer;
  applySlicerOptions(slicer, o, true);
  return slicer;
}

// The network's first volume node (slicer or ray caster), replaced by the --renderer one when
// that was asked for and differs; NULL when it has none.
SoNode* networkVolumeNode(SoSeparator* network, const Options& o) {
  SoSearchAction search;
  search.setType(SoVolumeSlicer::getClassTypeId());
  search.apply(network);
  if (!search.getPath()) {
    search.reset();
    search.setType(SoVolumeRaycaster::getClassTypeId());
    search.apply(network);
  }
  SoPath* path = search.getPath();
  if (!path) return nullptr;
  SoNode* node = path->getTail();
  const bool isRaycaster = node->isOfType(SoVolumeRaycaster::getClassTypeId());
  if (o.rendererGiven && isRaycaster != (o.renderer == "raycast") && path->getLength() >= 2) {
    SoNode* replacement = volumeNode(o);
    // The network's own compositing and shading carry over unless the options set them.
    if (isRaycaster) {
      auto* from = static_cast<SoVolumeRaycaster*>(node);
      auto* to = static_cast<SoVolumeSlicer*>(replacement);
      if (!o.modeGiven) to->compositing = from->compositing.getValue();
      if (!o.shading) to->shading = from->shading.getValue();
    } else {
      auto* from = static_cast<SoVolumeSlicer*>(node);
      auto* to = static_cast<SoVolumeRaycaster*>(replacement);
      if (!o.modeGiven) to->compositing = from->compositing.getValue();
      if (!o.shading) to->shading = from->shading.getValue();
    }
    static_cast<SoGroup*>(path->getNodeFromTail(1))->replaceChild(node, replacement);
    return replacement;
  }
  if (isRaycaster) applyRaycasterOptions(static_cast<SoVolumeRaycaster*>(node), o, false);
  else applySlicerOptions(static_cast<SoVolumeSlicer*>(node), o, false);
  return node;
}

// SoTFParams1D -> SoLUT1D -> SoLut -> SoVolumeSlicer, connected as in thesis Figure 4.4.
SoSeparator* tfNetwork(SoTFParams1D* params, const Options& o) {
  auto* net = new SoSeparator;
  auto* engine = new SoLUT1D;
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  auto* lut = new SoLut;
  lut->arrayColor.connectFrom(&engine->arrayColor);
  lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  lut->bitsUsed.connectFrom(&params->bitsUsed);
  lut->dataRange.connectFrom(&params->dataRange);
  net->addChild(lut);
  net->addChild(volumeNode(o));
  return net;
}

// The --volume file or the phantom.
std::shared_ptr<const Volume> loadCommandVolume(const Options& o) {
  try {
    if (!o.volume.empty()) {
      VolumeLoadOptions load;
      load.fileName = o.volume;
      if (o.rawDims[0] > 0) {
        static const std::pair<const char*, VoxelType> kTypes[] = {
            {"uint8", VoxelType::UNSIGNED_BYTE}, {"int8", VoxelType::SIGNED_BYTE}, {"uint16", VoxelType::UNSIGNED_SHORT},
            {"int16", VoxelType::SHORT},         {"int32", VoxelType::INT},        {"float32", VoxelType::FLOAT}};
        bool known = false;
        for (const auto& t : kTypes) {
          if (o.rawType == t.first) {
            load.voxelType = t.second;
            known = true;
          }
        }
        if (!known) throw UsageError{"--raw-type \"" + o.rawType + "\" is not uint8, int8, uint16, int16, int32 or float32"};
        load.format = VolumeFormat::RAW;
        load.dimensions = o.rawDims;
        load.spacing = o.rawSpacing;
      }
      return std::make_shared<const Volume>(loadVolume(load));
    } else {
      HeadPhantomOptions phantom;
      phantom.size = o.phantomSize;
      phantom.coverage = o.fullHead ? HeadPhantomCoverage::FULL_HEAD : HeadPhantomCoverage::CTA;
      return std::make_shared<const Volume>(makeHeadPhantom(phantom));
    }
  } catch (const Error& e) {
    throw UsageError{e.what()};
  }
}

} // namespace

int runRender(const std::vector<std::string>& args) {
  if (wantsHelp(args)) {
    std::fputs(kRenderHelp, stdout);
    return kExitOk;
  }
  const Options o = parse(args);
  SoDebugError::setHandlerCallback(printCoinMessage, nullptr);

  VolumeSource source;
  SoSeparator* network = nullptr;
  if (!o.network.empty()) {
    std::string error;
    network = ShapeTF::readIvFile(o.network, &error);
    if (!network) throw UsageError{error};
    network->ref();
    if (!networkVolumeNode(network, o)) {
      network->unref();
      throw UsageError{o.network + ": holds no SoVolumeSlicer node (nor an SoVolumeRaycaster)"};
    }
  } else if (SoTFParams2D* params2D = o.tf.empty() ? nullptr : loadTransferFunction2D(o.tf)) {
    // A 2D TF classifies post: pre-integration has no 2D table (the slicer would fall back with a
    // warning), so the render default changes only where the user did not choose.
    Options post = o;
    if (!o.classificationGiven) post.classification = "post";
    network = tf2DNetwork(params2D, volumeNode(post), kTf2DGradientEntries);
    network->ref();
    params2D->unref();
  } else {
    SoTFParams1D* params = nullptr;
    if (!o.tf.empty()) {
      params = loadTransferFunction(o.tf);
    } else {
      std::string error;
      SoSeparator* builtIn = ShapeTF::readIvString(kDefaultTf, "built-in CTA_1", &error);
      if (!builtIn) throw UsageError{error};
      builtIn->ref();
      params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(builtIn, SoTFParams1D::getClassTypeId()));
      params->ref();
      builtIn->unref();
    }
    network = tfNetwork(params, o);
    network->ref();
    params->unref();
  }

  warnRaycasterWith2DTable(network);

  // A loader in the network wins over --volume/--phantom: frame its volume.
  bool networkLoads = false;
  if (auto* loader = static_cast<SoLoadRaw*>(ShapeTF::findFirstNode(network, SoLoadRaw::getClassTypeId()))) {
    if (auto loaded = loader->getVolume()) {
      source.volume = loaded;
      networkLoads = true;
    } else {
      const std::string why = loader->errorMessage.getValue().getString();
      network->unref();
      throw UsageError{o.network + ": its SoLoadRaw has no volume" + (why.empty() ? std::string() : ": " + why)};
    }
  }
  if (!networkLoads) {
    try {
      source.volume = loadCommandVolume(o);
    } catch (const UsageError&) {
      network->unref();
      throw;
    }
  }
  auto* root = new SoSeparator;
  root->ref();
  // The phantom's default view looks into the open skull from above and behind.
  const bool phantomView = !o.viewGiven && !networkLoads && o.volume.empty();
  root->addChild(ShapeTF::makeOrbitCamera(volumeBox(*source.volume), phantomView ? 180.0f : o.azimuth,
                                          phantomView ? 60.0f : o.elevation, o.width, o.height));
  if (!networkLoads) {
    auto* callback = new SoCallback;
    callback->setCallback(setVolume, &source);
    root->addChild(callback);
  }
  root->addChild(network);
  network->unref();

  int status = kExitOk;
  try {
    ShapeTF::OffscreenImageRenderer renderer(o.width, o.height);
    const auto pixels = renderer.render(root);
    writePng(o.output, o.width, o.height, 3, pixels, true);
  } catch (const Error& e) {
    root->unref();
    throw UsageError{e.what()};
  }
  root->unref();
  return status;
}

} // namespace shapetf::cli
