#include <ShapeTF/internal/LeanWrite.h>

#include <Inventor/SoPath.h>
#include <Inventor/actions/SoSearchAction.h>
#include <Inventor/actions/SoWriteAction.h>
#include <Inventor/engines/SoEngine.h>
#include <Inventor/engines/SoEngineOutput.h>
#include <Inventor/fields/SoField.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/nodes/SoNode.h>

#include <set>

namespace ShapeTF::internal {

namespace {

bool isUnder(SoNode* root, SoFieldContainer* container) {
  if (!root || !container || !container->isOfType(SoNode::getClassTypeId())) return false;
  if (container == root) return true;
  SoSearchAction search;
  search.setNode(static_cast<SoNode*>(container));
  search.setSearchingAll(TRUE);
  search.apply(root);
  return search.getPath() != nullptr;
}

void markRecursively(SoFieldContainer* container, SoNode* root, std::set<SoFieldContainer*>& seen) {
  // An engine network may be a cycle through field connections; each container is visited once.
  if (!container || !seen.insert(container).second) return;
  SoFieldList fields;
  container->getFields(fields);
  for (int i = 0; i < fields.getLength(); ++i) {
    SoField* field = fields[i];
    if (!field->isConnected()) continue;
    // Coin writes an engine master with the connection, and a node master's connection only when
    // the node is in the written graph (the app writes its network without its editor scene);
    // otherwise the field must keep its literal, or it is read back with neither value nor source.
    SoEngineOutput* output = nullptr;
    SoField* master = nullptr;
    if (field->getConnectedEngine(output) && output) {
      field->setDefault(TRUE);
      markRecursively(output->getContainer(), root, seen);
    } else if (field->getConnectedField(master) && master && isUnder(root, master->getContainer())) {
      field->setDefault(TRUE);
    }
  }
}

void leanWrite(SoAction* action, SoNode* node) {
  // Both passes of SoWriteAction (counting references, then writing) must see the same flags,
  // so the fields are marked on each visit rather than only when text is written.
  SoNode* root = nullptr;
  if (action->getWhatAppliedTo() == SoAction::NODE) root = action->getNodeAppliedTo();
  else if (action->getWhatAppliedTo() == SoAction::PATH && action->getPathAppliedTo())
    root = action->getPathAppliedTo()->getHead();
  std::set<SoFieldContainer*> seen;
  markRecursively(node, root, seen);
  SoNode::writeS(action, node);
}
} // namespace

void markConnectedFieldsDefault(SoFieldContainer* container, SoNode* writtenRoot) {
  std::set<SoFieldContainer*> seen;
  markRecursively(container, writtenRoot, seen);
}

void writeConnectedFieldsLean(SoType type) {
  SoWriteAction::addMethod(type, leanWrite);
}

} // namespace ShapeTF::internal
