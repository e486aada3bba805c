#include "CtaTraining.h"

#include "support/TestSupport.h"

#include <ShapeTF/nodes/SoPCA.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <catch2/catch.hpp>

#include <string>

namespace shapetf::test {

SoTFParams1D* loadCta(int i) {
  std::string error;
  SoTFParams1D* tf = loadTransferFunction(ctaPath(i), &error);
  INFO(error);
  REQUIRE(tf);
  return tf;
}

void saveCtas(SoPCA& pca, int first, int last, const std::function<void(int)>& afterSave) {
  const int step = last >= first ? 1 : -1;
  for (int i = first; i != last + step; i += step) {
    SoTFParams1D* tf = loadCta(i);
    pca.params.setValue(tf);
    pca.save.touch();
    if (afterSave) afterSave(i);
    tf->unref();
  }
}

} // namespace shapetf::test
