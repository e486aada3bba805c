#pragma once
/// \file
/// SoTFEditorGUI: the user-interface node of the TF editor (thesis 4.1.2, SoRadTFEEditorGUI). It
/// holds every field a panel needs, so that a Qt panel, a Python script and a test all drive the
/// editor through the same fields: the editor's command fields, mirrored, and global options of
/// its own (units, the global colourbar, loading and saving TFs and colourbars).
///
/// Mirrored fields: this node declares every field of SoTransferEditor's list
/// SHAPETF_TRANSFER_EDITOR_GUI_FIELDS (nodes/SoTransferEditor.h), the same names, types and
/// defaults, so a field added to that list appears here without further code. Setting `editor`
/// to an SoTransferEditor connects each field below from the
/// editor's field of the same name (the editor's values are taken first), and a value written to
/// this node's field is passed on to the editor's (triggers are passed on only); so writing either
/// side changes both, while the editor itself holds no connection to this node (a written network
/// reads back the same). A mirrored field the editor lacks (or
/// with another type) is named in `status` and a warning. `editor` NULL or another type: nothing
/// is connected (another type also warns). Connections of an earlier editor are removed.
///   params (SoSFNode), selected (SoSFInt32), isSimple, active, useGlobalColors (SoSFBool),
///   currentTrapezoidColors (SoMFColor), addTrapezoid, removeSelected, undo, redo (SoSFTrigger),
///   zoom, scroll (SoSFFloat), logHistogram, modulateLutByAlpha, showGlobalBar (SoSFBool),
///   selectedPart (SoSFEnum), trackPointer (SoSFBool), and the read-outs pointerInside (SoSFBool), pointerValue,
///   pointerOpacity (SoSFFloat) and readout (SoSFString), which an application shows in its
///   status bar. Their meaning, ranges and defaults are SoTransferEditor's.
///
/// Fields of the description `params` (mirrored the same way from the description in `params`,
/// an SoTFParams1D or SoTFParams2D, and its SoGlobalLUT, whenever those change; with no
/// description they are not connected):
///   - units (SoSFEnum Units): HOUNSFIELD, NORMALIZED or SCALAR, as SoTFParams::units.
///     Default HOUNSFIELD.
///   - globalLUTColors (SoMFColor), globalLUTPositions (SoMFFloat): the global colourbar (thesis
///     4.2.2), as SoGlobalLUT's colors and positions. Writing them when the description has no
///     SoGlobalLUT gives it one. A bar that breaks the rules of core/ColorBar.h is kept (the LUT
///     repairs it) and its problems are named in `status`. Default empty.
///
/// File commands (each reports in `status`; a failure changes nothing and also warns):
///   - tfFile (SoSFString): the .iv file for loadTF and saveTF. Default "".
///   - loadTF (SoSFTrigger): reads the first description of params' kind (SoTFParams1D or
///     SoTFParams2D) in tfFile into `params` (primitives, colourbar, data range, bits, units; for
///     2D also the gradient range and gradient units). Refused when the file cannot be read, holds
///     no description of that kind (a 1D file does not load into a 2D description: convert it with
///     `shapetf convert --to 2d`), or has entries that cannot be used (toModel's problems).
///   - saveTF (SoSFTrigger): writes `params` (1D or 2D) to tfFile (atomically: a failed write keeps
///     the file).
///   - colorBarFile (SoSFString): the .iv file for loadColorBar and saveColorBar. Default "".
///   - loadColorBar (SoSFTrigger): reads the first SoGlobalLUT of colorBarFile into the
///     description's colourbar. Refused when unreadable, without an SoGlobalLUT, or malformed.
///   - saveColorBar (SoSFTrigger): writes the description's colourbar as an SoGlobalLUT file.
/// State (outputs, set by the node):
///   - modified (SoSFBool): TRUE after the description changed since it was last loaded, saved or
///     given to this node; an application asks before quitting with unsaved changes. Writable
///     (FALSE to mark the current state as kept). Default FALSE.
///   - status (SoSFString): the result of the last command or the last problem. Default "".
///   - failed (SoSFBool): TRUE when `status` reports a refusal or a problem. Default FALSE.
///
/// File format / defaults:
/// \code
/// SoTFEditorGUI {
///   editor NULL
///   params NULL
///   selected -1
///   isSimple FALSE
///   active FALSE
///   useGlobalColors FALSE
///   currentTrapezoidColors [ ]
///   zoom 1
///   scroll 0
///   logHistogram FALSE
///   modulateLutByAlpha TRUE
///   showGlobalBar TRUE
///   selectedPart PLATEAU
///   trackPointer TRUE
///   pointerInside FALSE
///   pointerValue 0
///   pointerOpacity 0
///   readout ""
///   units HOUNSFIELD
///   globalLUTColors [ ]
///   globalLUTPositions [ ]
///   tfFile ""
///   colorBarFile ""
///   modified FALSE
///   status ""
///   failed FALSE
/// }
/// \endcode
/// (The triggers are not written.)

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/nodes/SoTransferEditor.h>

#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/fields/SoSFTrigger.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <string>
#include <utility>
#include <vector>

class SoTFParams;

/// The user-interface node of the TF editor (thesis 4.1.2); see the file description.
class SHAPETF_EXPORT SoTFEditorGUI : public SoNode {
  SO_NODE_HEADER(SoTFEditorGUI);

public:
  /// Units of the description's data values, as SoTFParams::Units.
  enum Units { HOUNSFIELD, NORMALIZED, SCALAR };

  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  /// A panel with no editor connected.
  SoTFEditorGUI();
  SoTFEditorGUI(const SoTFEditorGUI&) = delete;
  SoTFEditorGUI& operator=(const SoTFEditorGUI&) = delete;

  /// The SoTransferEditor whose fields are mirrored. Default NULL.
  SoSFNode editor;
  // Mirrored from the editor (one list, declared in nodes/SoTransferEditor.h).
  SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_DECLARE_FIELD)
  // Of the description.
  /// Units of the description (Units), mirrored from SoTFParams::units. Default HOUNSFIELD.
  SoSFEnum units;
  /// Colours of the description's global colourbar (SoGlobalLUT::colors). Default empty.
  SoMFColor globalLUTColors;
  /// Positions in [0, 1] of the global colourbar's colours (SoGlobalLUT::positions). Default empty.
  SoMFFloat globalLUTPositions;
  // Files.
  /// The .iv file for loadTF and saveTF. Default "".
  SoSFString tfFile;
  /// Reads the first description of params' kind (SoTFParams1D or SoTFParams2D) of tfFile into
  /// `params` (refused, with the reason in `status`).
  SoSFTrigger loadTF;
  /// Writes `params` to tfFile atomically.
  SoSFTrigger saveTF;
  /// The .iv file for loadColorBar and saveColorBar. Default "".
  SoSFString colorBarFile;
  /// Reads the first SoGlobalLUT of colorBarFile into the description's colourbar.
  SoSFTrigger loadColorBar;
  /// Writes the description's colourbar to colorBarFile as an SoGlobalLUT file.
  SoSFTrigger saveColorBar;
  // State.
  /// TRUE after the description changed since it was loaded, saved or given; writable. Default FALSE.
  SoSFBool modified;
  /// Output: the result of the last command or the last problem. Default "".
  SoSFString status;
  /// Output: TRUE when `status` reports a refusal or a problem. Default FALSE.
  SoSFBool failed;

  /// The names of the mirrored fields, in the order of SHAPETF_TRANSFER_EDITOR_GUI_FIELDS.
  static std::vector<std::string> mirroredFieldNames();

  /// Passes a changed field on to the editor or the description, then notifies as SoNode does.
  void notify(SoNotList* list) override;

protected:
  ~SoTFEditorGUI() override;
  /// Reads the fields, then connects the editor and the description that were read.
  SbBool readInstance(SoInput* in, unsigned short flags) override;

private:
  void connectEditor();
  void connectDescription();
  void disconnectAll(std::vector<std::pair<SoField*, SoField*>>& pairs);
  void mirror(SoField* mine, SoField* theirs, std::vector<std::pair<SoField*, SoField*>>& pairs);
  bool forward(const SoField* changed, const std::vector<std::pair<SoField*, SoField*>>& pairs);
  SoTFParams* description() const;
  void doLoadTF();
  void doSaveTF();
  void doLoadColorBar();
  void doSaveColorBar();
  void colorBarEdited();
  void report(const std::string& message, bool problem);
  void setModified(bool value);

  std::vector<std::pair<SoField*, SoField*>> editorPairs_;
  std::vector<std::pair<SoField*, SoField*>> descriptionPairs_;
  SoNode* connectedEditor_ = nullptr;
  SoNode* connectedParams_ = nullptr;
  SoNode* connectedLut_ = nullptr;
  int busy_ = 0;
};
