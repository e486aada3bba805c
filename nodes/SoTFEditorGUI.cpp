#include <ShapeTF/nodes/SoTFEditorGUI.h>

#include <ShapeTF/internal/JoinSentences.h>
#include <ShapeTF/nodes/IvFile.h>
#include <ShapeTF/nodes/SoGlobalLUT.h>
#include <ShapeTF/nodes/SoTFParams1D.h>
#include <ShapeTF/nodes/SoTFParams2D.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/errors/SoDebugError.h>
#include <Inventor/lists/SoFieldList.h>
#include <Inventor/misc/SoNotification.h>
#include <Inventor/nodes/SoSeparator.h>

using ShapeTF::internal::joinSentences;

namespace {

bool isConnectedFrom(SoField* slave, SoField* master) {
  SoFieldList masters;
  slave->getConnections(masters);
  for (int i = 0; i < masters.getLength(); ++i) {
    if (masters[i] == master) return true;
  }
  return false;
}

// Holds a node alive while this node keeps a pointer to it (compared on later changes).
void hold(SoNode*& slot, SoNode* node) {
  if (node) node->ref();
  if (slot) slot->unref();
  slot = node;
}

} // namespace

SO_NODE_SOURCE(SoTFEditorGUI);

namespace {
void copyEnumNames(SoSFEnum* field, const char* name) { SoTransferEditor::copyEnumNames(name, *field); }
void copyEnumNames(SoField*, const char*) {}
} // namespace

void SoTFEditorGUI::initClass() {
  if (getClassTypeId() != SoType::badType()) return;
  SoTFParams1D::initClass();
  SoTFParams2D::initClass();
  SoTransferEditor::initClass();
  SO_NODE_INIT_CLASS(SoTFEditorGUI, SoNode, "Node");
}

SoTFEditorGUI::SoTFEditorGUI() {
  ++busy_; // the defaults set below are not commands
  SO_NODE_CONSTRUCTOR(SoTFEditorGUI);
  SO_NODE_ADD_FIELD(editor, (nullptr));
#define SHAPETF_ADD_GUI_FIELD(type, name, value) SO_NODE_ADD_FIELD(name, value);
  SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_ADD_GUI_FIELD)
#undef SHAPETF_ADD_GUI_FIELD
  // Enum fields take the editor's value names (per field: the class list stays the editor's).
#define SHAPETF_COPY_ENUM_NAMES(type, name, value) copyEnumNames(&name, #name);
  SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_COPY_ENUM_NAMES)
#undef SHAPETF_COPY_ENUM_NAMES
  SO_NODE_ADD_FIELD(units, (HOUNSFIELD));
  SO_NODE_DEFINE_ENUM_VALUE(Units, HOUNSFIELD);
  SO_NODE_DEFINE_ENUM_VALUE(Units, NORMALIZED);
  SO_NODE_DEFINE_ENUM_VALUE(Units, SCALAR);
  SO_NODE_SET_SF_ENUM_TYPE(units, Units);
  SO_NODE_ADD_FIELD(globalLUTColors, (SbColor(0, 0, 0)));
  SO_NODE_ADD_FIELD(globalLUTPositions, (0.0f));
  SO_NODE_ADD_FIELD(tfFile, (""));
  SO_NODE_ADD_FIELD(loadTF, ());
  SO_NODE_ADD_FIELD(saveTF, ());
  SO_NODE_ADD_FIELD(colorBarFile, (""));
  SO_NODE_ADD_FIELD(loadColorBar, ());
  SO_NODE_ADD_FIELD(saveColorBar, ());
  SO_NODE_ADD_FIELD(modified, (FALSE));
  SO_NODE_ADD_FIELD(status, (""));
  SO_NODE_ADD_FIELD(failed, (FALSE));
  for (SoMField* f : {static_cast<SoMField*>(&currentTrapezoidColors), static_cast<SoMField*>(&globalLUTColors),
                      static_cast<SoMField*>(&globalLUTPositions)}) {
    f->setNum(0);
    f->setDefault(TRUE);
  }
  --busy_;
}

SoTFEditorGUI::~SoTFEditorGUI() {
  disconnectAll(editorPairs_);
  disconnectAll(descriptionPairs_);
  hold(connectedEditor_, nullptr);
  hold(connectedParams_, nullptr);
  hold(connectedLut_, nullptr);
}

std::vector<std::string> SoTFEditorGUI::mirroredFieldNames() {
#define SHAPETF_FIELD_NAME(type, name, value) #name,
  return {SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_FIELD_NAME)};
#undef SHAPETF_FIELD_NAME
}

SoTFParams* SoTFEditorGUI::description() const {
  SoNode* n = params.getValue();
  return n && n->isOfType(SoTFParams::getClassTypeId()) ? static_cast<SoTFParams*>(n) : nullptr;
}

void SoTFEditorGUI::report(const std::string& message, bool problem) {
  ++busy_;
  status.setValue(message.c_str());
  if (bool(failed.getValue()) != problem) failed.setValue(problem);
  --busy_;
  if (problem) SoDebugError::postWarning("SoTFEditorGUI", "%s", message.c_str());
}

void SoTFEditorGUI::setModified(bool value) {
  if (bool(modified.getValue()) == value) return;
  ++busy_;
  modified.setValue(value);
  --busy_;
}

void SoTFEditorGUI::mirror(SoField* mine, SoField* theirs, std::vector<std::pair<SoField*, SoField*>>& pairs) {
  // Only this node's fields are connected (from the other side), so that the editor and the
  // description stay free of connections to it and a written network reads back as it was; this
  // node's own writes are forwarded in notify(). Triggers carry no value: forwarded only.
  if (!mine->isOfType(SoSFTrigger::getClassTypeId()) && !isConnectedFrom(mine, theirs)) {
    ++busy_;
    mine->copyFrom(*theirs); // connecting without notification does not pull the value
    mine->connectFrom(theirs, TRUE);
    --busy_;
  }
  pairs.emplace_back(mine, theirs);
}

void SoTFEditorGUI::disconnectAll(std::vector<std::pair<SoField*, SoField*>>& pairs) {
  ++busy_;
  for (auto& [mine, theirs] : pairs) {
    if (isConnectedFrom(mine, theirs)) mine->disconnect(theirs);
  }
  --busy_;
  pairs.clear();
}

bool SoTFEditorGUI::forward(const SoField* changed, const std::vector<std::pair<SoField*, SoField*>>& pairs) {
  for (const auto& [mine, theirs] : pairs) {
    if (mine != changed) continue;
    if (mine->isOfType(SoSFTrigger::getClassTypeId())) {
      theirs->touch();
      theirs->setDefault(TRUE); // a touched trigger would be written, and fire again when read
    } else if (!mine->isSame(*theirs)) {
      // Written here, not through the connection: pass it on. The other side's notification comes
      // back through the connection with equal values, which ends the exchange.
      theirs->copyFrom(*mine);
    }
    return true;
  }
  return false;
}

void SoTFEditorGUI::connectEditor() {
  disconnectAll(editorPairs_);
  SoNode* e = editor.getValue();
  hold(connectedEditor_, e); // also a node of another type, so that it is reported once
  if (e && !e->isOfType(SoTransferEditor::getClassTypeId())) {
    report(std::string("SoTFEditorGUI.editor is ") + e->getTypeId().getName().getString() +
               ", not an SoTransferEditor: nothing connected",
           true);
  } else if (e) {
    std::vector<std::string> missing;
    for (const std::string& name : mirroredFieldNames()) {
      SoField* mine = getField(name.c_str());
      SoField* theirs = e->getField(name.c_str());
      if (!theirs || theirs->getTypeId() != mine->getTypeId()) {
        missing.push_back(name);
        continue;
      }
      mirror(mine, theirs, editorPairs_);
    }
    if (!missing.empty()) report("SoTFEditorGUI: the editor has no field (of the same type) for: " + joinSentences(missing), true);
  }
  connectDescription();
}

void SoTFEditorGUI::connectDescription() {
  disconnectAll(descriptionPairs_);
  SoTFParams* p = description();
  hold(connectedParams_, p);
  hold(connectedLut_, nullptr);
  if (!p) return;
  mirror(&units, &p->units, descriptionPairs_);
  SoNode* g = p->globalLUT.getValue();
  if (g && g->isOfType(SoGlobalLUT::getClassTypeId())) {
    auto* lut = static_cast<SoGlobalLUT*>(g);
    hold(connectedLut_, lut);
    mirror(&globalLUTColors, &lut->colors, descriptionPairs_);
    mirror(&globalLUTPositions, &lut->positions, descriptionPairs_);
  } else {
    ++busy_;
    globalLUTColors.setNum(0);
    globalLUTPositions.setNum(0);
    --busy_;
  }
}

void SoTFEditorGUI::notify(SoNotList* list) {
  SoNode::notify(list);
  if (busy_) return;
  SoField* f = list ? list->getLastField() : nullptr;
  if (!f) return;
  if (f->getContainer() == this && f->isOfType(SoSFTrigger::getClassTypeId())) f->setDefault(TRUE);
  if (f == &editor) {
    // The field also passes on every change inside the editor; only a new node matters.
    if (editor.getValue() != connectedEditor_) {
      connectEditor();
      setModified(false);
    }
  } else if (f == &params) {
    SoTFParams* p = description();
    if (p != connectedParams_) {
      connectDescription();
      setModified(false);
    } else if (p) {
      // The description's contents changed; it may have a new colourbar node.
      if (p->globalLUT.getValue() != connectedLut_) connectDescription();
      setModified(true);
    }
  } else if (f == &loadTF) {
    doLoadTF();
  } else if (f == &saveTF) {
    doSaveTF();
  } else if (f == &loadColorBar) {
    doLoadColorBar();
  } else if (f == &saveColorBar) {
    doSaveColorBar();
  } else if (f == &globalLUTColors || f == &globalLUTPositions) {
    if (connectedLut_) forward(f, descriptionPairs_);
    colorBarEdited();
  } else if (!forward(f, editorPairs_)) {
    forward(f, descriptionPairs_);
  }
}

SbBool SoTFEditorGUI::readInstance(SoInput* in, unsigned short flags) {
  ++busy_;
  const SbBool ok = SoNode::readInstance(in, flags);
  --busy_;
  connectEditor();
  setModified(false);
  return ok;
}

void SoTFEditorGUI::doLoadColorBar() {
  SoTFParams* p = description();
  const std::string path = colorBarFile.getValue().getString();
  if (!p) return report("loadColorBar: params holds no SoTFParams1D or SoTFParams2D", true);
  if (path.empty()) return report("loadColorBar: colorBarFile is empty", true);
  std::string error;
  SoSeparator* root = ShapeTF::readIvFile(path, &error);
  if (!root) return report("loadColorBar: " + error, true);
  root->ref();
  auto* found = static_cast<SoGlobalLUT*>(ShapeTF::findFirstNode(root, SoGlobalLUT::getClassTypeId()));
  shapetf::ColorBar bar;
  if (found) bar = found->toModel();
  root->unref();
  if (!found) return report("loadColorBar: " + path + " holds no SoGlobalLUT", true);
  const std::vector<std::string> problems = shapetf::checkColorBar(bar);
  if (!problems.empty()) return report("loadColorBar: " + path + " not loaded: " + joinSentences(problems), true);
  SoNode* g = p->globalLUT.getValue();
  if (g && g->isOfType(SoGlobalLUT::getClassTypeId())) {
    static_cast<SoGlobalLUT*>(g)->setFromModel(bar);
  } else {
    auto* lut = new SoGlobalLUT;
    lut->setFromModel(bar);
    p->globalLUT.setValue(lut);
  }
  report("Loaded a colourbar of " + std::to_string(bar.positions.size()) + " colours from " + path, false);
}

void SoTFEditorGUI::doSaveColorBar() {
  SoTFParams* p = description();
  const std::string path = colorBarFile.getValue().getString();
  if (!p) return report("saveColorBar: params holds no SoTFParams1D or SoTFParams2D", true);
  if (path.empty()) return report("saveColorBar: colorBarFile is empty", true);
  SoNode* g = p->globalLUT.getValue();
  if (!g || !g->isOfType(SoGlobalLUT::getClassTypeId())) {
    return report("saveColorBar: the description has no global colourbar", true);
  }
  auto* copy = new SoGlobalLUT;
  copy->ref();
  copy->setFromModel(static_cast<SoGlobalLUT*>(g)->toModel());
  std::string error;
  const bool ok = ShapeTF::writeIvFile(path, copy, &error);
  copy->unref();
  if (!ok) return report("saveColorBar: " + error, true);
  report("Saved the colourbar to " + path, false);
}

void SoTFEditorGUI::colorBarEdited() {
  SoTFParams* p = description();
  if (!p) return report("globalLUTColors/globalLUTPositions: params holds no SoTFParams1D or SoTFParams2D; not applied", true);
  if (!connectedLut_) {
    auto* lut = new SoGlobalLUT;
    lut->colors = globalLUTColors;
    lut->positions = globalLUTPositions;
    p->globalLUT.setValue(lut); // notifies through params, which connects the new bar
    if (!connectedLut_) connectDescription();
  }
  shapetf::ColorBar bar = static_cast<SoGlobalLUT*>(connectedLut_)->toModel();
  const std::vector<std::string> problems = shapetf::checkColorBar(bar);
  report(problems.empty() ? "Colourbar: " + std::to_string(bar.positions.size()) + " colours"
                          : "Colourbar kept as written, repaired for the LUT: " + joinSentences(problems),
         false);
  if (!problems.empty()) {
    // Shown to the user as a problem, but not posted as a warning: the bar may be mid-edit.
    ++busy_;
    failed.setValue(TRUE);
    --busy_;
  }
}
