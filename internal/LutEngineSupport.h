#pragma once
// What the LUT engines SoLUT1D and SoLUT2D share: warnings posted once until their cause changes,
// the bitsUsed clamp, the reading of the description and the writing of a table to the
// arrayColor / arrayAlpha outputs. Internal.

#include <ShapeTF/core/Rgb.h>
#include <ShapeTF/core/TrapezoidValidity.h>

#include <Inventor/SbName.h>
#include <Inventor/nodes/SoNode.h>

#include <functional>
#include <string>
#include <vector>

class SoEngineOutput;

namespace ShapeTF::internal {

/// warn(key, message).
using LutWarn = std::function<void(const std::string&, const std::string&)>;

/// Posts `message` as a warning of `engine` unless `key` is among `lastKeys`, the keys of the
/// previous evaluation; adds the key to `currentKeys`. So a bad input warns once, not on each
/// evaluation, and again after it was fixed and broken anew.
void warnOnce(const char* engine, const std::string& lastKeys, std::string& currentKeys, const std::string& key,
              const std::string& message);

/// bitsUsed clamped to [1, 16], with a warning naming the value when it is outside.
int clampBitsUsed(int bits, const LutWarn& warn);

/// Sets `count` entries on every field connected to `colorOutput` (SoMFColor) and `alphaOutput`
/// (SoMFFloat).
void writeLutOutputs(SoEngineOutput& colorOutput, SoEngineOutput& alphaOutput, int count, const shapetf::Rgb* colors,
                     const float* alpha);

/// The description the engine's params field holds, as the model to sample: the node's problems
/// and each invalid primitive ("<primitive> i is invalid (...)") warned. A node that is not a
/// Params gives the empty model (a black, transparent table), with a warning.
template <class Params, class Model, class Primitive, class Check>
Model describedModel(SoNode* node, const char* primitive, std::vector<Primitive> Model::*primitives, Check check,
                     const LutWarn& warn) {
  Model tf;
  if (node && node->isOfType(Params::getClassTypeId())) {
    std::vector<std::string> problems;
    tf = static_cast<Params*>(node)->toModel(&problems);
    for (const auto& p : problems) warn(p, p);
    const std::vector<Primitive>& list = tf.*primitives;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const auto violations = check(list[i]);
      if (violations.empty()) continue;
      const std::string text = std::string(primitive) + " " + std::to_string(i) + " is invalid (" +
                               shapetf::describeViolations(violations) + "): repaired for the LUT";
      warn(text, text);
    }
  } else if (node) {
    const std::string text = std::string("params holds a ") + node->getTypeId().getName().getString() + ", not an " +
                             Params::getClassTypeId().getName().getString() + ": the LUT is black and transparent";
    warn(text, text);
  }
  return tf;
}

} // namespace ShapeTF::internal
