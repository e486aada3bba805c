#pragma once
// SoTFEditorGUI over an SoTransferEditor editing a description of type Params (SoTFParams1D or
// SoTFParams2D) that starts with one default Primitive (SoTrapezoid or SoTrapezoid2D); no GL.

#include <ShapeTF/nodes/SoTFEditorGUI.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/nodes/SoSeparator.h>

namespace shapetf::test {

template <class Params, class Primitive>
struct EditorGuiRig {
  EditorGuiRig() {
    root = new SoSeparator;
    root->ref();
    params = new Params;
    params->trapezoids.set1Value(0, new Primitive);
    editor = new SoTransferEditor;
    editor->params = params;
    gui = new SoTFEditorGUI;
    root->addChild(editor);
    root->addChild(gui);
    gui->editor = editor;
  }
  ~EditorGuiRig() { root->unref(); }
  EditorGuiRig(const EditorGuiRig&) = delete;
  EditorGuiRig& operator=(const EditorGuiRig&) = delete;

  SoSeparator* root;
  Params* params;
  SoTransferEditor* editor;
  SoTFEditorGUI* gui;
};

} // namespace shapetf::test
