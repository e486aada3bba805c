#include "EditorImageScene.h"

#include <ShapeTF/nodes/SoTransferEditor.h>
#include <ShapeTF/render/OffscreenImageRenderer.h>

#include <Inventor/nodes/SoOrthographicCamera.h>
#include <Inventor/nodes/SoSeparator.h>

namespace shapetf::test {

EditorImageScene::EditorImageScene(SoNode* params) : root_(new SoSeparator), editor_(new SoTransferEditor) {
  root_->ref();
  root_->addChild(editor_);
  editor_->params = params;
}

EditorImageScene::~EditorImageScene() { root_->unref(); }

std::vector<std::uint8_t> EditorImageScene::render(int width, int height) {
  if (!renderer_ || width != width_ || height != height_) {
    renderer_ = std::make_unique<ShapeTF::OffscreenImageRenderer>(width, height);
    renderer_->setBackground(0.09f, 0.1f, 0.12f);
    width_ = width;
    height_ = height;
  }
  return renderer_->render(root_);
}

SbViewVolume EditorImageScene::viewVolume(int width, int height) const {
  return editor_->getCamera()->getViewVolume(static_cast<float>(width) / static_cast<float>(height));
}

} // namespace shapetf::test
