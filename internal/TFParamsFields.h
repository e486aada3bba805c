#pragma once
// What SoTFParams1D and SoTFParams2D share: the primitive list (trapezoids, of which only the
// nodes of the node's child type count), the units enum and the globalLUT / dataRange / bitsUsed
// fields with their checks. Templates over the node so that each node keeps its own API and file
// format; `name` is the node's class name, which every problem message starts with. Internal.

#include <ShapeTF/core/ColorBar.h>
#include <ShapeTF/core/Error.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>

#include <Inventor/SbName.h>
#include <Inventor/fields/SoFieldData.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/nodes/SoNode.h>

#include <cmath>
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

/// Registers Node::Units by name and sets it as node.units's enum type (the constructor's
/// SO_NODE_DEFINE_ENUM_VALUE / SO_NODE_SET_SF_ENUM_TYPE, on the class's own field data).
template <class Node> void defineUnitsEnum(Node& node) {
  // Public through the base: the node class declares its override protected.
  auto* data = const_cast<SoFieldData*>(static_cast<const SoFieldContainer&>(node).getFieldData());
  data->addEnumValue("Units", "HOUNSFIELD", Node::HOUNSFIELD);
  data->addEnumValue("Units", "NORMALIZED", Node::NORMALIZED);
  data->addEnumValue("Units", "SCALAR", Node::SCALAR);
  int num = 0;
  const int* values = nullptr;
  const SbName* names = nullptr;
  data->getEnumData("Units", num, values, names);
  node.units.setEnums(num, values, names);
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

/// Reads globalLUT, dataRange and bitsUsed into `tf`; bad values keep the model's defaults and
/// are reported.
template <class Node, class Model>
void readSharedFields(const Node& node, const char* name, Model& tf, const ProblemReport& report) {
  if (SoNode* g = node.globalLUT.getValue()) {
    if (isChild<SoGlobalLUT>(g)) {
      tf.globalColors = static_cast<SoGlobalLUT*>(g)->toModel();
    } else {
      report(std::string(name) + ".globalLUT is " + g->getTypeId().getName().getString() +
             ", not an SoGlobalLUT: ignored");
    }
  }
  const SbVec2f range = node.dataRange.getValue();
  if (std::isfinite(range[0]) && std::isfinite(range[1]) && range[0] < range[1]) {
    tf.dataMin = range[0];
    tf.dataMax = range[1];
  } else {
    report(std::string(name) + ".dataRange " + formatNumber(range[0]) + " " + formatNumber(range[1]) +
           " is not a finite range with min < max: using " + formatNumber(tf.dataMin) + " " +
           formatNumber(tf.dataMax));
  }
  const int bits = node.bitsUsed.getValue();
  if (bits >= 1 && bits <= 16) {
    tf.bitsUsed = bits;
  } else {
    report(std::string(name) + ".bitsUsed " + std::to_string(bits) + " is outside [1, 16]: using " +
           std::to_string(tf.bitsUsed));
  }
}

/// Writes globalLUT (removed for an empty colourbar), dataRange and bitsUsed from `tf`, touching
/// only the fields whose value changes.
template <class Node, class Model> void writeSharedFields(Node& node, const Model& tf) {
  if (tf.globalColors.positions.empty() && tf.globalColors.colors.empty()) {
    if (node.globalLUT.getValue()) node.globalLUT.setValue(nullptr);
  } else {
    SoNode* g = node.globalLUT.getValue();
    if (!isChild<SoGlobalLUT>(g)) {
      g = new SoGlobalLUT;
      node.globalLUT.setValue(g);
    }
    static_cast<SoGlobalLUT*>(g)->setFromModel(tf.globalColors);
  }
  if (node.dataRange.getValue() != SbVec2f(tf.dataMin, tf.dataMax)) node.dataRange.setValue(tf.dataMin, tf.dataMax);
  if (node.bitsUsed.getValue() != tf.bitsUsed) node.bitsUsed.setValue(tf.bitsUsed);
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
