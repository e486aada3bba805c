#include "Command.h"

#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoTFParams1D.h>

#include <Inventor/nodes/SoSeparator.h>

namespace shapetf::cli {

SoTFParams1D* loadTransferFunction(const std::string& path) {
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) throw UsageError{error};
  root->ref();
  SoNode* found = ShapeTF::findFirstNode(root, SoTFParams1D::getClassTypeId());
  if (!found) {
    root->unref();
    throw UsageError{path + ": holds no SoTFParams1D node"};
  }
  found->ref();
  root->unref();
  return static_cast<SoTFParams1D*>(found);
}

bool wantsHelp(const std::vector<std::string>& args) {
  for (const auto& a : args)
    if (a == "-h" || a == "--help") return true;
  return false;
}

} // namespace shapetf::cli
