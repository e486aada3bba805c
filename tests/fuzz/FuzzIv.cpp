// Fuzz harness: any bytes read as an .iv scene with every ShapeTF type registered, then each
// description found in it sampled into a LUT and checked, as `shapetf lut` and `check` would.
#include <ShapeTF/ShapeTF.h>
#include <ShapeTF/core/LutSampler.h>
#include <ShapeTF/core/TrapezoidValidity.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/nodes/SoSeparator.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ShapeTF::init();
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string error;
  std::vector<std::string> warnings;
  SoSeparator* root = ShapeTF::readIvString(text, "fuzz.iv", &error, &warnings);
  if (!root) return 0;
  root->ref();
  if (SoNode* found = ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId())) {
    auto* params = static_cast<SoTFParams1D*>(found);
    std::vector<std::string> problems;
    const shapetf::TransferFunction tf = params->toModel(&problems);
    for (const auto& t : tf.trapezoids) (void)shapetf::checkTrapezoid(t);
    (void)shapetf::checkColorBar(tf.globalColors);
    shapetf::Lut lut;
    shapetf::sampleLut(tf, 1 << tf.bitsUsed, lut);
    (void)ShapeTF::writeIvString(params);
  }
  root->unref();
  return 0;
}
