#pragma once
// Lean written networks (issue 14): SoWriteAction writes a connected field of a ShapeTF node as
// its connection only, without the literal value Coin puts before the `=`, where Coin writes the
// master too (an engine, or a node in the written graph): the value then comes from the master on
// every read. For SoLut's 4096-entry arrays fed by SoLUT1D the literal was 30 times the size of
// the rest of the network. Internal: ShapeTF.cpp registers the node types in ShapeTF::init().

#include <Inventor/SoType.h>

class SoFieldContainer;
class SoNode;

namespace ShapeTF::internal {

/// Makes SoWriteAction mark the connected fields of nodes of `type` (and of the engines feeding
/// them) default before writing them, so that only the connection is written.
void writeConnectedFieldsLean(SoType type);

/// Marks the connected fields of `container` whose master Coin writes too (an engine, or a node
/// under `writtenRoot`) default (not written as a literal), then does the
/// same for the engines its fields are connected from. Values and connections are unchanged.
void markConnectedFieldsDefault(SoFieldContainer* container, SoNode* writtenRoot);

} // namespace ShapeTF::internal
