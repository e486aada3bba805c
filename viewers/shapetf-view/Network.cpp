#include "Network.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoSeparator.h>
#include <Inventor/sensors/SoFieldSensor.h>

namespace shapetf::view {

namespace {

template <class T>
T* findNode(SoNode* root) {
  return static_cast<T*>(ShapeTF::findFirstNode(root, T::getClassTypeId()));
}

} // namespace

Network::Network() = default;
Network::~Network() { clear(); }

void Network::clear() {
  loadSensor_.reset();
  loadDone_ = {};
  if (loader_) loader_->setProgressCallback({});
  if (root_) root_->unref();
  root_ = nullptr;
  gui_ = nullptr;
  editor_ = nullptr;
  pca_ = nullptr;
  loader_ = nullptr;
  path_.clear();
}

bool Network::open(const std::string& path, std::string* error) {
  std::string message;
  SoSeparator* root = ShapeTF::readIvFile(path, &message);
  if (!root) {
    if (error) *error = message;
    return false;
  }
  root->ref();
  auto* editor = findNode<SoTransferEditor>(root);
  if (!editor) {
    root->unref();
    if (error) *error = path + ": the network has no SoTransferEditor, nothing to edit";
    return false;
  }
  auto* gui = findNode<SoTFEditorGUI>(root);
  if (!gui) {
    gui = new SoTFEditorGUI;
    gui->editor = editor;
    root->addChild(gui);
  } else if (gui->editor.getValue() == nullptr) {
    gui->editor = editor;
  }
  clear();
  root_ = root;
  path_ = path;
  editor_ = editor;
  gui_ = gui;
  pca_ = findNode<SoPCA>(root);
  loader_ = findNode<SoLoadRaw>(root);
  if (loader_) {
    // The network's own volume loads before the window shows it (scripted runs and screenshots see
    // it at once); every later load runs on the loader's worker thread, so the view stays live.
    loader_->update();
    if (loader_->asynchronous.isDefault()) {
      loader_->asynchronous = TRUE;
      loader_->asynchronous.setDefault(TRUE); // the app's choice, not the network's: not saved
    }
  }
  return true;
}

bool Network::save(const std::string& path, std::string* error) const {
  if (!root_) {
    if (error) *error = "no network is open";
    return false;
  }
  return ShapeTF::writeIvFile(path, root_, error);
}

SoTFParams* Network::description() const {
  if (!gui_) return nullptr;
  SoNode* n = gui_->params.getValue();
  return n && n->isOfType(SoTFParams::getClassTypeId()) ? static_cast<SoTFParams*>(n) : nullptr;
}

bool Network::setVolume(const std::string& file, std::string* error) {
  if (!loader_) {
    if (error) *error = (path_.empty() ? std::string("the network") : path_) + " has no SoLoadRaw to load a volume into";
    return false;
  }
  const SbString previous = loader_->fileName.getValue();
  loader_->fileName.setValue(file.c_str());
  loader_->update();
  if (loader_->status.getValue() == "FAILED") {
    if (error) *error = loader_->errorMessage.getValue().getString();
    // The loader keeps its previous volume; its fileName goes back too, so a save keeps working.
    loader_->fileName.setValue(previous);
    loader_->update();
    return false;
  }
  return true;
}

bool Network::setVolumeInBackground(const std::string& file, std::function<void(float)> progress,
                                    std::function<void(bool, const std::string&)> done, std::string* error) {
  if (!loader_) {
    if (error) *error = (path_.empty() ? std::string("the network") : path_) + " has no SoLoadRaw to load a volume into";
    return false;
  }
  if (!loadSensor_) loadSensor_ = std::make_unique<SoFieldSensor>(&Network::loaderStatusChanged, this);
  if (!loadSensor_->getAttachedField()) {
    loadSensor_->attach(&loader_->status);
    previousVolume_ = loader_->fileName.getValue().getString();
  }
  loadDone_ = std::move(done);
  loader_->setProgressCallback([progress = std::move(progress)](float fraction) {
    if (progress) progress(fraction);
    return true;
  });
  loader_->fileName.setValue(file.c_str());
  loader_->startLoading();
  // Nothing to wait for (the same inputs as the volume's, or a synchronous loader): answer now.
  if (!loader_->isLoading()) loaderStatusChanged(this, nullptr);
  return true;
}

void Network::loaderStatusChanged(void* data, SoSensor*) {
  auto* self = static_cast<Network*>(data);
  SoLoadRaw* loader = self->loader_;
  if (!loader || loader->isLoading() || loader->status.getValue() == "LOADING") return;
  const bool ok = loader->status.getValue() != "FAILED";
  const std::string message = loader->errorMessage.getValue().getString();
  // Finished: stop listening first, so that restoring the fileName below is not taken for an answer
  // (detached, not deleted: this runs inside the sensor's own callback).
  self->loadSensor_->detach();
  loader->setProgressCallback({});
  auto done = std::move(self->loadDone_);
  self->loadDone_ = {};
  if (!ok) {
    // As setVolume(): the previous volume stays, and so does its fileName, so that a save keeps working.
    loader->fileName.setValue(self->previousVolume_.c_str());
    loader->startLoading();
  }
  if (done) done(ok, message);
}

} // namespace shapetf::view
