#include "Network.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoLoadRaw.h>
#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoSeparator.h>

namespace shapetf::view {

namespace {

template <class T>
T* findNode(SoNode* root) {
  return static_cast<T*>(ShapeTF::findFirstNode(root, T::getClassTypeId()));
}

} // namespace

Network::~Network() { clear(); }

void Network::clear() {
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
  if (loader_) loader_->update();
  return true;
}

bool Network::save(const std::string& path, std::string* error) const {
  if (!root_) {
    if (error) *error = "no network is open";
    return false;
  }
  return ShapeTF::writeIvFile(path, root_, error);
}

SoTFParams1D* Network::description() const {
  if (!gui_) return nullptr;
  SoNode* n = gui_->params.getValue();
  return n && n->isOfType(SoTFParams1D::getClassTypeId()) ? static_cast<SoTFParams1D*>(n) : nullptr;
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

} // namespace shapetf::view
