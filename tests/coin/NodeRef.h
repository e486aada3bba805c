#pragma once
// A test's reference on a Coin node: ref() now, unref() at the end of the scope.
#include <Inventor/nodes/SoNode.h>

namespace shapetf::test {

struct Ref {
  explicit Ref(SoNode* n) : node(n) { node->ref(); }
  ~Ref() { node->unref(); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  SoNode* node;
};

} // namespace shapetf::test
