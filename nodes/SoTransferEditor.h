#pragma once
/// \file
/// SoTransferEditor: the transfer-function editor of thesis chapter 4 (SoRadTransferEditor),
/// a nodekit that draws a description and edits it in place with draggers; with a 2D description
/// (issue 16) also its plane of value x gradient magnitude.
///
/// It edits the SoTFParams1D or SoTFParams2D in `params` directly (no copy): everything that holds
/// the same node, an SoLUT1D or SoLUT2D, an SoPCA, a renderer, follows every edit through Coin
/// notification, also during a drag (each motion event writes the trapezoid's fields).
///
/// View: the kit contains its own SoOrthographicCamera (part "camera") looking at the rectangle
/// shapetf::layout::kView{Left,Right,Bottom,Top} (about [-0.1, 1.04] x [-0.32, 0.55]) of its own
/// world: x in [0,1] is the visible data window (zoom/scroll), opacity h is at y = 0.5 h, the
/// colourbars, the scroll bar and the zoom slider lie below y = 0 (core/EditorLayout.h). Put the
/// kit under its own viewport (a viewport-group node, or a separate render area) beside a 3D view;
/// any viewport shows everything: the kit fits its camera to the viewport (wider: margin left and
/// right; narrower than about 1.3:1: margin above and below) and sizes its labels in pixels, so
/// that they shrink with the viewport and never overlap. Drawn with a base-colour light model.
///
/// Contents, bottom to top: the histogram backdrop; the data axis with round ticks labelled in the
/// description's `units` (HU, 0..1, or scalars 0..2^bitsUsed-1, see core/EditorView.h); every
/// trapezoid or ramp as three line draggers and four point draggers (thesis Figure 4.7; a ramp
/// has no right slope or lower-right point), the selected one highlighted in amber, inactive ones
/// grey and dashed; colourbars (A) the selected primitive's colours under its base, (B) the LUT
/// of the description, (C) the global colourbar with one triangle dragger per colour position; the
/// scroll-bar thumb and the zoom knob; each named primitive's tissue name (SoTrapezoid::tissue,
/// e.g. "vessels") centred over its plateau just above its top edge (below it near opacity 1),
/// amber when selected, dark grey when inactive; unnamed primitives show no label. Each motion rule and restriction is in
/// core/TrapezoidEditing.h: a drag goes to the valid position nearest to the pointer's request
/// (shapetf::projectPart), so a blocked component slides along its limit while the other moves.
/// Where handles overlap, a press grabs the one nearest to the pointer (points before lines
/// before areas at equal distance); Shift+press at the same place takes the next one. Pressing any
/// dragger of a primitive selects it and the pressed part (selectedPart).
/// Keys: Left/Right move the selected part by one LUT entry (Shift: ten), Up/Down change its
/// height by 0.01 (Shift: 0.1) where it has one, each key one undo step, moved by the same rules
/// as a drag; Tab / Shift+Tab select the next / previous part (on to the next primitive after the
/// last); Delete removes the selected primitive; Ctrl+Z undoes, Ctrl+Y redoes; +/- zoom by 1.5x;
/// Ctrl+Left/Right (and Left/Right with nothing selected) scroll by a tenth of the view.
///
/// Fields:
///   - params (SoSFNode): the SoTFParams1D or SoTFParams2D to edit. Anything else is reported
///     (SoDebugError) and nothing is drawn or edited. Default NULL.
///   - histogram (SoMFFloat): bin counts drawn behind the curves (e.g. connected from SoLoadRaw's
///     output of the same name). Non-finite or negative counts count as 0. Default empty (none).
///   - histogramRange (SoSFVec2f): data values of the first bin's left edge and the last bin's
///     right edge (data units, as SoLoadRaw's output). 0 0 means the description's dataRange.
///     Default 0 0.
///   - logHistogram (SoSFBool): bars of height log(1 + count) instead of count. Default FALSE.
///   - jointHistogram (SoMFFloat): the plane's backdrop with a 2D description: counts, index
///     g * valueBins + v (connect SoGradientVolume's output of the same name). Drawn with grey
///     log(1 + count) / log(1 + max count); non-finite or negative counts count as 0. Nothing is
///     drawn (with a warning) when the count of entries is not valueBins * gradientBins. Default
///     empty.
///   - jointSize (SoSFVec2i32): valueBins and gradientBins of jointHistogram. Default 0 0.
///   - jointValueRange (SoSFVec2f): data values of the first value bin's left edge and the last
///     one's right edge; 0 0 means the description's dataRange. Default 0 0.
///   - jointGradientRange (SoSFVec2f): gradient magnitudes (HU/mm) of the first gradient bin's
///     lower edge and the last one's upper edge; 0 0 means the description's gradientRange.
///     A range that is not finite with min < max draws no histogram, with a warning. Default 0 0.
///   - selected (SoSFInt32): index of the selected trapezoid in params' trapezoids (counting
///     SoTrapezoid entries only), -1 for none. A value out of range is refused with an error
///     message and the previous selection stays. Default -1.
///   - isSimple, active, useGlobalColors (SoSFBool): the selected primitive's flags; they follow
///     the selection, and writing one edits the selected primitive (isSimple TRUE keeps the two
///     left points and moves the right ones to 1; FALSE mirrors the left slope, see
///     shapetf::fromRamp). Written with nothing selected: refused with a warning. Defaults FALSE,
///     FALSE, FALSE (the values with nothing selected).
///   - currentTrapezoidColors (SoMFColor): the selected primitive's six anchor colours (thesis
///     4.2.2); writing six colours edits them, another count is refused with a warning. Default
///     empty (nothing selected).
///   - addTrapezoid (SoSFTrigger): appends a trapezoid centred in the visible window, its base 40%
///     of the visible width, height 0.75, and selects it.
///   - removeSelected (SoSFTrigger): removes the selected primitive (a warning when none).
///   - undo, redo (SoSFTrigger): step through the edit history (a whole drag is one edit; every
///     command and field edit above is one edit). A change somebody else makes to the description
///     (an SoTFCommand running "sharpen the vessels", an SoPCA slider, a script) is one edit too:
///     it is recorded when the delay queue next runs (so a command that rewrites every trapezoid
///     is one step) or before the editor's next own edit, whichever comes first; one undo then
///     restores the whole TF as it was before. Up to 200 steps.
///   - zoom (SoSFFloat): magnification in [1, 21]; values outside are clamped with a warning.
///     Default 1.
///   - scroll (SoSFFloat): window position in [0, 1] (0 left end, 1 right end); clamped with a
///     warning. Default 0.
///   - modulateLutByAlpha (SoSFBool): colourbar B shows colour times alpha. Default TRUE.
///   - showGlobalBar (SoSFBool): show colourbar C and its triangle draggers. Default TRUE.
///   - selectedPart (SoSFEnum Part): the part of the selected primitive the keys move: LOWER_LEFT,
///     UPPER_LEFT, UPPER_RIGHT, LOWER_RIGHT, LEFT_SLOPE, RIGHT_SLOPE, PLATEAU; set by a press on a
///     part and by Tab. A ramp has no LOWER_RIGHT or RIGHT_SLOPE: there the keys move nothing.
///     Default PLATEAU.
///   - trackPointer (SoSFBool): follow the pointer over the editor for the read-outs below. Each
///     change of them notifies the scene like any field, so a render area that also shows a
///     volume redraws it while the pointer moves over the editor (SoQt merges the redraws); FALSE
///     keeps the pointer read-outs as they are (the dragged part's values are still shown).
///     Default TRUE.
/// Read-outs (outputs, set by the editor, never written to files):
///   - pointerInside (SoSFBool): the pointer is over the curve area (or, with a 2D description,
///     over the plane). Default FALSE.
///   - pointerValue (SoSFFloat): the data value under the pointer in the axis units (HU,
///     0..1 or scalars, as the axis). Default 0.
///   - pointerOpacity (SoSFFloat): the opacity of the resulting LUT at that value (over the plane:
///     of the 2D LUT at that value and the pointer's gradient magnitude, which the read-out adds).
///     Default 0.
///   - readout (SoSFString): the line drawn at the top right of the editor: pointer value and
///     opacity, or while a part is dragged (or moved by a key) its new positions and height in
///     the axis units. Default "".
/// The fields from `params` to `readout` in SHAPETF_TRANSFER_EDITOR_GUI_FIELDS are those an
/// SoTFEditorGUI mirrors.
/// 2D view (params holds an SoTFParams2D; core/Editor2DLayout.h, core/TrapezoidEditing2D.h): the
/// camera then also shows the plane above the 1D view (world y from 0.66, gradient 0, to 1.16,
/// gradient 1; the top of the shown rectangle moves from 0.56 to 1.24). x is the same visible
/// value window in both, so zoom and scroll act on both. The plane shows the joint histogram
/// (below) as a log-grey image, the gradient axis with ticks in the description's gradientUnits,
/// and each primitive's footprint: the outer rectangle (where its opacity is above 0) thin, the
/// inner one (both plateaus) thick; amber for the selected one. Every primitive has a body point
/// at the centre of its inner rectangle: a press selects it, a drag moves it on both axes. The
/// selected one also has its four value edges and four gradient edges as line draggers (each
/// moves one position) and the eight corners of its rectangles as point draggers (each moves a
/// value and a gradient position); every motion keeps thesis 4.2.1's restrictions on each axis,
/// sliding along a limit as in 1D; heights are edited in the 1D view. The 1D view below shows
/// the value trapezoids with their 1D draggers as for a 1D description (the keys act there too),
/// while its curve, its LUT colourbar and the pointer opacity show the profile at the selected
/// primitive's gradient band (the middle of its gradient plateau, drawn as a dashed line across
/// the plane): every primitive's value trapezoid times its gradient shape there, i.e. that row of
/// the 2D LUT. Undo and redo restore both axes. A new trapezoid (addTrapezoid) covers the whole
/// gradient range.
///
/// The global colourbar itself is edited in params' SoGlobalLUT (its colors and positions);
/// the triangle draggers move its positions, which must stay ascending in [0,1].
///
/// File format / defaults:
/// \code
/// SoTransferEditor {
///   params NULL
///   histogram [ ]
///   histogramRange 0 0
///   jointHistogram [ ]
///   jointSize 0 0
///   jointValueRange 0 0
///   jointGradientRange 0 0
///   logHistogram FALSE
///   selected -1
///   isSimple FALSE
///   active FALSE
///   useGlobalColors FALSE
///   currentTrapezoidColors [ ]
///   zoom 1
///   scroll 0
///   modulateLutByAlpha TRUE
///   showGlobalBar TRUE
///   selectedPart PLATEAU
///   trackPointer TRUE
/// }
/// \endcode
/// (The triggers addTrapezoid, removeSelected, undo, redo and the read-outs are not written.)
#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/EditHistory.h>
#include <ShapeTF/core/EditorView.h>
#include <ShapeTF/core/TrapezoidEditing.h>
#include <ShapeTF/core/TrapezoidEditing2D.h>

#include <Inventor/SbLinear.h>
#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/fields/SoSFTrigger.h>
#include <Inventor/fields/SoSFVec2f.h>
#include <Inventor/fields/SoSFVec2i32.h>
#include <Inventor/nodekits/SoBaseKit.h>
#include <Inventor/nodekits/SoSubKit.h>

#include <memory>
#include <string>
#include <vector>

/// The editor's fields that SoTFEditorGUI mirrors, as X(field type, name, default): declared and
/// added from this one list by both nodes, so a field added here appears in both.
#define SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(X)                                                            \
  X(SoSFNode, params, (nullptr))                                                                         \
  X(SoSFInt32, selected, (-1))                                                                           \
  X(SoSFBool, isSimple, (FALSE))                                                                         \
  X(SoSFBool, active, (FALSE))                                                                           \
  X(SoSFBool, useGlobalColors, (FALSE))                                                                  \
  X(SoMFColor, currentTrapezoidColors, (SbColor(1, 1, 1)))                                               \
  X(SoSFTrigger, addTrapezoid, ())                                                                       \
  X(SoSFTrigger, removeSelected, ())                                                                     \
  X(SoSFTrigger, undo, ())                                                                               \
  X(SoSFTrigger, redo, ())                                                                               \
  X(SoSFFloat, zoom, (1.0f))                                                                             \
  X(SoSFFloat, scroll, (0.0f))                                                                           \
  X(SoSFBool, logHistogram, (FALSE))                                                                     \
  X(SoSFBool, modulateLutByAlpha, (TRUE))                                                                \
  X(SoSFBool, showGlobalBar, (TRUE))                                                                     \
  X(SoSFEnum, selectedPart, (SoTransferEditor::PLATEAU))                                                 \
  X(SoSFBool, trackPointer, (TRUE))                                                                      \
  X(SoSFBool, pointerInside, (FALSE))                                                                    \
  X(SoSFFloat, pointerValue, (0.0f))                                                                     \
  X(SoSFFloat, pointerOpacity, (0.0f))                                                                   \
  X(SoSFString, readout, (""))

/// Declares one field of SHAPETF_TRANSFER_EDITOR_GUI_FIELDS (used as its X).
#define SHAPETF_DECLARE_FIELD(type, name, value) type name;

class SoFieldSensor;
class SoKeyboardEvent;
class SoOrthographicCamera;
class SoSensor;
class SoTFParams1D;
namespace shapetf::internal {
class EditorHandles;
class TransferEditorController;
} // namespace shapetf::internal

/// The transfer-function editor nodekit (1D, and 2D with an SoTFParams2D); see the file description.
class SHAPETF_EXPORT SoTransferEditor : public SoBaseKit {
  typedef SoBaseKit inherited;
  SO_KIT_HEADER(SoTransferEditor);
  SO_KIT_CATALOG_ENTRY_HEADER(topSeparator);
  SO_KIT_CATALOG_ENTRY_HEADER(camera);
  SO_KIT_CATALOG_ENTRY_HEADER(lightModel);
  SO_KIT_CATALOG_ENTRY_HEADER(planeGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(histogramGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(axisGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(colorBarGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(tissueLabelGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(readoutGroup);
  SO_KIT_CATALOG_ENTRY_HEADER(handleGroup);

public:
  /// Parts of a trapezoid, in the order of shapetf::TrapezoidPart (the values of selectedPart).
  enum Part {
    LOWER_LEFT,  ///< the lower left point
    UPPER_LEFT,  ///< the upper left point
    UPPER_RIGHT, ///< the upper right point
    LOWER_RIGHT, ///< the lower right point
    LEFT_SLOPE,  ///< the left slope (both left points)
    RIGHT_SLOPE, ///< the right slope (both right points)
    PLATEAU      ///< the plateau (the whole trapezoid, and its height)
  };

  /// Registers the class and the draggers it uses with Coin (ShapeTF::init() calls it).
  static void initClass();
  /// An editor with no description (nothing to draw).
  SoTransferEditor();

  /// Histogram bin counts drawn behind the curves; see the file description. Default empty.
  SoMFFloat histogram;
  /// Data values of the histogram's outer edges; 0 0: the description's dataRange. Default 0 0.
  SoSFVec2f histogramRange;
  /// The plane's joint histogram, index g * valueBins + v; see the file description. Default empty.
  SoMFFloat jointHistogram;
  /// valueBins and gradientBins of jointHistogram. Default 0 0.
  SoSFVec2i32 jointSize;
  /// Data values of jointHistogram's outer value edges; 0 0: the dataRange. Default 0 0.
  SoSFVec2f jointValueRange;
  /// HU/mm of jointHistogram's outer gradient edges; 0 0: the gradientRange. Default 0 0.
  SoSFVec2f jointGradientRange;
  /// \name The fields SoTFEditorGUI mirrors
  /// params, selected, isSimple, active, useGlobalColors, currentTrapezoidColors, addTrapezoid,
  /// removeSelected, undo, redo, zoom, scroll, logHistogram, modulateLutByAlpha, showGlobalBar,
  /// selectedPart, trackPointer and the read-outs pointerInside, pointerValue, pointerOpacity,
  /// readout (SHAPETF_TRANSFER_EDITOR_GUI_FIELDS); each is described in the file description.
  ///@{
  SHAPETF_TRANSFER_EDITOR_GUI_FIELDS(SHAPETF_DECLARE_FIELD)
  ///@}

  /// Gives `field` the value names of this class's enum field called `name` (for nodes that
  /// mirror it); nothing for another name. Call after SoTransferEditor::initClass().
  static void copyEnumNames(const char* name, SoSFEnum& field);

  /// Brings the drawing and the draggers up to date now (also done before each render, pick or
  /// event, so callers rarely need it).
  void update();

  /// The kit's camera (for projecting positions to pixels, e.g. in tests and scripts).
  SoOrthographicCamera* getCamera();

  /// World point (the kit's own 2D units) where a press grabs part `part` of trapezoid `index`
  /// (a point's centre, a line's middle); (0,0,0) when there is no such dragger.
  SbVec3f getPartGrabPoint(int index, shapetf::TrapezoidPart part);
  /// World point where a press grabs plane handle `handle` of primitive `index` of a 2D
  /// description (a point's centre, an edge's middle). The edges and corners are shown, and can
  /// be grabbed, for the selected primitive only; the body for every primitive. (0,0,0) when
  /// there is no such dragger (a 1D description, no such primitive, a combination that is no
  /// handle).
  SbVec3f getPlaneGrabPoint(int index, const shapetf::PlaneHandle& handle);
  /// World point where a press grabs the triangle of global colour position `index`; (0,0,0)
  /// when there is none.
  SbVec3f getColorPositionGrabPoint(int index);
  /// World point where a press grabs the scroll-bar thumb (its centre).
  SbVec3f getScrollGrabPoint();
  /// World point where a press grabs the zoom knob.
  SbVec3f getZoomGrabPoint();

  /// The candidates of the last press under the pointer, best first (see above), as parts of
  /// trapezoids (index, part); other draggers (plane handles included) as index -1. For tests.
  std::vector<std::pair<int, shapetf::TrapezoidPart>> getLastPressCandidates() const;

  /// Steps undo can go back in the edit history; an outside change not yet recorded (see undo
  /// above) is recorded first.
  std::size_t getUndoCount() const;
  /// Steps redo can go forward; an outside change not yet recorded is recorded first.
  std::size_t getRedoCount() const;

  /// Internal: the behaviour behind the fields (internal/TransferEditorController.h).
  shapetf::internal::TransferEditorController* controller() { return controller_.get(); }

  SoTransferEditor(const SoTransferEditor&) = delete;            ///< Nodes are not copied by value.
  SoTransferEditor& operator=(const SoTransferEditor&) = delete; ///< Nodes are not copied by value.

  /// Fits the camera to the viewport and brings the drawing up to date, then renders the parts.
  void GLRender(SoGLRenderAction* action) override;
  /// Keys (see above), then the press is given to the nearest dragger, other events to the parts.
  void handleEvent(SoHandleEventAction* action) override;
  /// Picks the parts as they are drawn now.
  void rayPick(SoRayPickAction* action) override;
  /// The bounding box of the parts as they are drawn now.
  void getBoundingBox(SoGetBoundingBoxAction* action) override;
  /// Traverses the parts as they are drawn now.
  void callback(SoCallbackAction* action) override;

protected:
  ~SoTransferEditor() override;
  /// The parts and the read-outs are rebuilt from the fields: files carry only the fields.
  void setDefaultOnNonWritingFields() override;
  /// A copy gets draggers of its own, bound to its own behaviour (Coin's kit copy would share
  /// the original's drag callbacks).
  void copyContents(const SoFieldContainer* from, SbBool copyConnections) override;
  /// Fields read from a file do not run commands; the state is checked once after reading.
  SbBool readInstance(SoInput* in, unsigned short flags) override;

private:
  friend class shapetf::internal::TransferEditorController;
  /// Keyboard shortcuts (see above), as writes to the command fields; true when the key was used.
  bool handleKey(const SoKeyboardEvent* event);
  std::unique_ptr<shapetf::internal::TransferEditorController> controller_;
  std::vector<SoFieldSensor*> sensors_;
};
