#include <ShapeTF/internal/LeanWrite.h>

#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/engines/SoEngine.h>
#include <Inventor/engines/SoEngineOutput.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/nodes/SoNode.h>

#include <set>

namespace ShapeTF::internal {

namespace {

void markRecursively(SoFieldContainer* container, std::set<SoFieldContainer*>& seen) {
  // An engine network may be a cycle through field connections; each container is visited once.
  if (!container || !seen.insert(container).second) return;
  SoFieldList fields;
  container->getFields(fields);
  for (int i = 0; i < fields.getLength(); ++i) {
    SoField* field = fields[i];
    if (!field->isConnected()) continue;
    field->setDefault(TRUE);
    SoEngineOutput* output = nullptr;
    if (field->getConnectedEngine(output) && output) markRecursively(output->getContainer(), seen);
  }
}

void leanWrite(SoAction* action, SoNode* node) {
  // Both passes of SoWriteAction (counting references, then writing) must see the same flags,
  // so the fields are marked on each visit rather than only when text is written.
  markConnectedFieldsDefault(node);
  SoNode::writeS(action, node);
}

} // namespace

void markConnectedFieldsDefault(SoFieldContainer* container) {
  std::set<SoFieldContainer*> seen;
  markRecursively(container, seen);
}

void writeConnectedFieldsLean(SoType type) {
  SoWriteAction::addMethod(type, leanWrite);
}

} // namespace ShapeTF::internal
