// An outside Coin program: reads a TF file with ShapeTF's nodes and samples its LUT via SoLUT1D.
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/engines/SoLUT1D.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/SoDB.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  SoDB::init();
  ShapeTF::init();
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(argv[1], &error);
  if (!root) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  root->ref();
  auto* params = static_cast<SoTFParams1D*>(ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId()));
  if (!params) return 1;
  SoLUT1D* lut = new SoLUT1D;
  lut->ref();
  lut->params.setValue(params);
  SoMFFloat alpha;
  alpha.connectFrom(&lut->arrayAlpha);
  std::printf("entries %d alpha[3072] %g\n", alpha.getNum(), alpha[3072]);
  alpha.disconnect();
  lut->unref();
  root->unref();
  return 0;
}
