#include "RenderTf2D.h"

#include "Command.h"

#include <ShapeTF/engines/SoLUT2D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGradientVolume.h>
#include <ShapeTF/nodes/SoLut.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoVolumeRaycaster.h>

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/lists/SoPathList.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>

namespace shapetf::cli {

SoTFParams2D* loadTransferFunction2D(const std::string& path) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) throw UsageError{error};
  root->ref();
  const bool has2D = ShapeTF::findFirstNode(root, SoTFParams2D::getClassTypeId()) != nullptr;
  const bool has1D = ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()) != nullptr;
  root->unref();
  if (!has2D) return nullptr;
  if (has1D) throw UsageError{path + ": holds both an SoTFParams1D and an SoTFParams2D; give a file with one of them"};
  // readFile checks the description (every problem named with its field and value).
  SoTFParams2D* params = SoTFParams2D::readFile(path, &error);
  if (!params) throw UsageError{error};
  return params;
}

SoSeparator* tf2DNetwork(SoTFParams2D* params, SoNode* volumeNode, int gradientEntries) {
  auto* net = new SoSeparator;
  const bool raycast = volumeNode->isOfType(SoVolumeRaycaster::getClassTypeId());
  if (!raycast) {
    // The slicer would compute the same gradient itself; SoGradientVolume does it once, in the
    // graph, where the histograms are also at hand. The ray caster does not use it.
    net->addChild(new SoGradientVolume);
  }
  auto* engine = new SoLUT2D;
  engine->params.setValue(params);
  engine->bitsUsed.connectFrom(&params->bitsUsed);
  engine->gradientEntries = gradientEntries;
  auto* lut = new SoLut;
  lut->arrayColor.connectFrom(&engine->arrayColor);
  lut->arrayAlpha.connectFrom(&engine->arrayAlpha);
  lut->bitsUsed.connectFrom(&params->bitsUsed);
  lut->gradientEntries.connectFrom(&engine->gradientEntries);
  lut->dataRange.connectFrom(&params->dataRange);
  lut->gradientRange.connectFrom(&params->gradientRange);
  net->addChild(lut);
  net->addChild(volumeNode);
  return net;
}

bool warnRaycasterWith2DTable(SoNode* root) {
  SoSearchAction search;
  search.setType(SoVolumeRaycaster::getClassTypeId());
  search.setSearchingAll(TRUE);
  search.apply(root);
  if (!search.getPath()) return false;
  search.reset();
  search.setType(SoLut::getClassTypeId());
  search.setInterest(SoSearchAction::ALL);
  search.setSearchingAll(TRUE);
  search.apply(root);
  const SoPathList& paths = search.getPaths();
  bool twoD = false;
  for (int i = 0; i < paths.getLength(); ++i)
    if (static_cast<SoLut*>(paths[i]->getTail())->gradientEntries.getValue() > 1) twoD = true;
  if (!twoD) return false;
  // SoVolumeRaycaster has no 2D classification: SoLut hands it the table's value envelope.
  std::fputs("shapetf render: warning: the ray caster does not classify by gradient magnitude; it renders this 2D "
             "TF with its value envelope (per value the largest opacity over all gradient magnitudes, as a 1D TF). "
             "Use --renderer slices (the default) for the 2D classification.\n",
             stderr);
  return true;
}

} // namespace shapetf::cli
