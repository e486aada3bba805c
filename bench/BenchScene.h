#pragma once
// What the rendering benches share: the volume handed to the scene without a loader node, the
// quiet Coin message handler, and the transfer function read from an .iv file. Header only: every
// .cpp in bench/ is a bench of its own (bench/CMakeLists.txt).

#include <ShapeTF/core/Volume.h>
#include <ShapeTF/elements/SoLoadedVolumeElement.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/actions/SoGetBoundingBoxAction.h>
#include <Inventor/errors/SoDebugError.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <memory>
#include <string>

namespace shapetf::bench {

/// The volume of a bench's scene, set by an SoCallback (makeNode()) as SoLoadRaw sets a loaded one:
/// the frames time the renderer, not the loader.
struct VolumeSource {
  std::shared_ptr<const Volume> volume;

  static void apply(void* data, SoAction* action) {
    if (!action->isOfType(SoGLRenderAction::getClassTypeId()) &&
        !action->isOfType(SoGetBoundingBoxAction::getClassTypeId()))
      return;
    SoLoadedVolumeElement::set(action->getState(), action->getCurPathTail(), static_cast<VolumeSource*>(data)->volume,
                               1);
  }
  /// An SoCallback that sets this volume (the source must outlive the node's renders).
  SoCallback* makeNode() {
    auto* callback = new SoCallback;
    callback->setCallback(&VolumeSource::apply, this);
    return callback;
  }
};

/// Coin's messages on stderr, less the glxglue_isdirect notice that every offscreen context posts.
inline void quietCoinMessages(const SoError* error, void*) {
  const std::string text = error->getDebugString().getString();
  if (text.find("glxglue_isdirect") == std::string::npos) std::fprintf(stderr, "%s\n", text.c_str());
}

/// The first SoTFParams1D of the .iv file `path`, its file's root referenced in `root` (the
/// caller unrefs it); NULL, with "<bench>: skipped, <reason>" printed, when there is none.
inline SoTFParams1D* readTransferFunction(const char* bench, const std::string& path, SoSeparator*& root) {
  std::string error;
  root = ShapeTF::readIvFile(path, &error);
  if (!root) {
    std::printf("%s: skipped, %s\n", bench, error.c_str());
    return nullptr;
  }
  root->ref();
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  if (!params) {
    std::printf("%s: skipped, %s holds no SoTFParams1D\n", bench, path.c_str());
    root->unref();
    root = nullptr;
  }
  return params;
}

/// The renderer's table of `params`: an SoLut whose arrays come from an SoLUT1D sampling `params`
/// and whose bitsUsed and dataRange are the description's. `engine` is that SoLUT1D, referenced
/// (the caller unrefs it).
inline SoLut* sampledLut(SoTFParams1D* params, SoLUT1D*& engine) {
  engine = new SoLUT1D;
  engine->ref();
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  auto* lut = new SoLut;
  lut->arrayColor.connectFrom(&engine->arrayColor);
  lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  lut->bitsUsed.connectFrom(&params->bitsUsed);
  lut->dataRange.connectFrom(&params->dataRange);
  return lut;
}

} // namespace shapetf::bench
