#include "Command.h"
#include "RenderOptions.h"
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

void applySlicerOptions(SoVolumeSlicer* slicer, const RenderOptions& o, bool all) {
  if (all || o.slicesGiven) slicer->numSlices = o.slices;
  if (all || o.modeGiven)
    slicer->compositing = o.mode == "mip" ? SoVolumeSlicer::MIP : (o.mode == "aip" ? SoVolumeSlicer::AIP : SoVolumeSlicer::ALPHA);
  if (all || o.textureGiven) slicer->textureMode = o.texture == "2d" ? SoVolumeSlicer::TEXTURE_2D : SoVolumeSlicer::TEXTURE_3D;
  if (all || o.shading) slicer->shading = o.shading;
  if (all || o.classificationGiven)
    slicer->classification = o.classification == "post" ? SoVolumeSlicer::POST : SoVolumeSlicer::PREINTEGRATED;
  if (all || o.interpolationGiven)
    slicer->interpolation = o.interpolation == "linear" ? SoVolumeSlicer::LINEAR : SoVolumeSlicer::CUBIC;
}

void applyRaycasterOptions(SoVolumeRaycaster* raycaster, const RenderOptions& o, bool all) {
  if (all || o.modeGiven)
    raycaster->compositing = o.mode == "mip" ? SoVolumeRaycaster::MIP : (o.mode == "aip" ? SoVolumeRaycaster::AIP : SoVolumeRaycaster::ALPHA);
  if (all || o.shading) raycaster->shading = o.shading;
  if (all || o.sampleDistanceGiven) raycaster->sampleDistance = o.sampleDistance;
  if (all || o.classificationGiven)
    raycaster->classification = o.classification == "post" ? SoVolumeRaycaster::POST : SoVolumeRaycaster::PREINTEGRATED;
  if (all || o.interpolationGiven)
    raycaster->interpolation = o.interpolation == "linear" ? SoVolumeRaycaster::LINEAR : SoVolumeRaycaster::CUBIC;
  if (all || o.backendGiven)
    raycaster->backend = o.backend == "gpu" ? SoVolumeRaycaster::GPU : (o.backend == "cpu" ? SoVolumeRaycaster::CPU : SoVolumeRaycaster::AUTO);
}

SoNode* volumeNode(const RenderOptions& o) {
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
SoNode* networkVolumeNode(SoSeparator* network, const RenderOptions& o) {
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
SoSeparator* tfNetwork(SoTFParams1D* params, const RenderOptions& o) {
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
std::shared_ptr<const Volume> loadCommandVolume(const RenderOptions& o) {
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
      phantom.psfFwhmVoxels = o.phantomPsf;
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
    std::fputs(renderHelp(), stdout);
    return kExitOk;
  }
  const RenderOptions o = parseRenderOptions(args);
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
    RenderOptions post = o;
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
