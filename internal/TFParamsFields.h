#pragma once
// The primitive-list code SoTFParams1D and SoTFParams2D share: their `trapezoids` (SoTFParams's
// field), of which only the nodes of each node's own child type (SoTrapezoid, SoTrapezoid2D)
// count, and the parameter-vector write. Templates over the child and model types, which differ;
// the shared fields themselves (units, globalLUT, dataRange, bitsUsed) and their checks are
// SoTFParams's. `name` is the node's class name, which every problem message starts with. Internal.

#include <ShapeTF/core/Error.h>

#include <Inventor/nodes/SoNode.h>

#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace ShapeTF::internal {

using ProblemReport = std::function<void(const std::string&)>;

/// `v` as the shortest text that reads back to it ("-1024", not "-1024.000000").
inline std::string formatNumber(float v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <class Child> bool isChild(const SoNode* n) { return n && n->isOfType(Child::getClassTypeId()); }

/// The number of entries of node.trapezoids that are a Child.
template <class Child, class Node> int countChildren(const Node& node) {
  int count = 0;
  for (int i = 0; i < node.trapezoids.getNum(); ++i) {
    if (isChild<Child>(node.trapezoids[i])) ++count;
  }
  return count;
}

/// The index-th Child of node.trapezoids (other entries skipped), NULL past the end.
template <class Child, class Node> Child* childAt(const Node& node, int index) {
  if (index < 0) return nullptr;
  for (int i = 0; i < node.trapezoids.getNum(); ++i) {
    SoNode* n = node.trapezoids[i];
    if (!isChild<Child>(n)) continue;
    if (index-- == 0) return static_cast<Child*>(n);
  }
  return nullptr;
}

/// Appends `get(child)` for each Child of node.trapezoids; other entries are reported and skipped.
template <class Child, class Node, class Primitive, class Get>
void readChildren(const Node& node, const char* name, std::vector<Primitive>& out, Get get,
                  const ProblemReport& report) {
  for (int i = 0; i < node.trapezoids.getNum(); ++i) {
    SoNode* n = node.trapezoids[i];
    if (isChild<Child>(n)) {
      out.push_back(get(*static_cast<Child*>(n)));
    } else {
      report(std::string(name) + ".trapezoids[" + std::to_string(i) + "] is " +
             (n ? std::string(n->getTypeId().getName().getString()) : std::string("NULL")) + ", not an " +
             Child::getClassTypeId().getName().getString() + ": skipped");
    }
  }
}

/// Makes node.trapezoids hold one Child per primitive, `set(child, primitive)` on each. When the
/// count matches, the existing children are edited in place (their sensors and connections stay).
template <class Child, class Node, class Primitive, class Set>
void writeChildren(Node& node, const std::vector<Primitive>& primitives, Set set) {
  const int count = static_cast<int>(primitives.size());
  if (countChildren<Child>(node) == count && node.trapezoids.getNum() == count) {
    for (int i = 0; i < count; ++i) set(*childAt<Child>(node, i), primitives[i]);
    return;
  }
  node.trapezoids.setNum(0);
  for (const auto& p : primitives) {
    Child* child = new Child;
    set(*child, p);
    node.trapezoids.set1Value(node.trapezoids.getNum(), child);
  }
}

/// shapetf::setParameterVector on `tf`; false with "name: reason" in `error` when it refuses.
template <class Model>
bool applyParameterVector(const char* name, Model& tf, const std::vector<float>& params, std::string* error) {
  try {
    shapetf::setParameterVector(tf, params);
  } catch (const shapetf::Error& e) {
    if (error) *error = std::string(name) + ": " + e.what();
    return false;
  }
  return true;
}

} // namespace ShapeTF::internal
