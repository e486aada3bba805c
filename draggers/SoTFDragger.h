#pragma once
/// \file
/// SoTFDragger: the abstract base of ShapeTF's editor draggers (points, lines, colour triangles,
/// scroll bar). It owns the motion: a press on the dragger's geometry starts a drag, each mouse
/// move is projected through an SbProjector onto the dragger's plane (z = constant in its parent's
/// space) and `translation` becomes the start translation plus the projected offset, restricted
/// to the directions `motion` allows.
///
/// Clients that restrict the motion (the SoTransferEditor) read getDragDelta() in a motion
/// callback, decide, and write `translation` back: the dragger never accumulates its own position,
/// every motion event is computed from the drag's start, so an overwritten translation does not
/// disturb the drag (this is how the editor shows the accepted, projected position).
///
/// Fields:
///   - translation (SoSFVec3f): position of the dragger in its parent's space. Default 0 0 0.
///   - motion (SoSFEnum Motion): HORIZONTAL (x only, an SbLineProjector), VERTICAL (y only, an
///     SbLineProjector) or PLANE (x and y, an SbPlaneProjector). Default PLANE.
///   - isActive (from SoDragger): TRUE while dragged.
///
/// Overlapping draggers: Coin starts the drag of the first dragger in traversal order whose
/// geometry is foremost under the pointer. A client that owns several draggers can decide
/// instead (setPressChooser()): for each press the chooser is asked, per dragger, for the picked
/// point that starts it (NULL: this dragger does not take the press). The SoTransferEditor uses
/// it so that the handle nearest to the pointer wins.
///
/// Geometry: each concrete class reads its parts once per class (the first instance) from
/// "\<ClassName\>.iv", searched in the SoInput directory list (SoInput::addDirectoryFirst()), and
/// falls back to the copy compiled into the library from draggers/geometry/\<ClassName\>.iv.
///
/// File format / defaults (for a concrete subclass):
/// \code
/// SoTFPointDragger {
///   translation 0 0 0
///   motion PLANE
/// }
/// \endcode
#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbLinear.h>
#include <Inventor/draggers/SoDragger.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFVec3f.h>
#include <Inventor/projectors/SbLineProjector.h>
#include <Inventor/projectors/SbPlaneProjector.h>

class SoFieldSensor;
class SoSensor;

/// The abstract base of ShapeTF's editor draggers; see the file description.
class SHAPETF_EXPORT SoTFDragger : public SoDragger {
  typedef SoDragger inherited;
  SO_KIT_ABSTRACT_HEADER(SoTFDragger);

public:
  /// The directions a drag may move: x only, y only, or both.
  enum Motion { HORIZONTAL, VERTICAL, PLANE };

  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();

  /// Position of the dragger in its parent's space. Default 0 0 0.
  SoSFVec3f translation;
  /// The directions a drag moves (Motion). Default PLANE.
  SoSFEnum motion;

  /// Offset of the pointer from the press point, in the parent's units, masked by `motion`;
  /// zero when not dragging.
  SbVec3f getDragDelta() const { return dragDelta_; }
  /// `translation` when the current drag started.
  SbVec3f getStartTranslation() const { return startTranslation_; }

  /// Decides which picked point, if any, starts a drag of `dragger` on a press (see above).
  using PressChooser = const SoPickedPoint* (*)(void* data, SoTFDragger* dragger, SoHandleEventAction* action);
  /// Installs `chooser` (NULL: Coin's rule, the foremost picked point).
  void setPressChooser(PressChooser chooser, void* data) {
    pressChooser_ = chooser;
    pressChooserData_ = data;
  }

  SoTFDragger(const SoTFDragger&) = delete;
  SoTFDragger& operator=(const SoTFDragger&) = delete;

protected:
  SoTFDragger();
  ~SoTFDragger() override;

  /// Connects (onoff TRUE) or disconnects the internal sensors and field connections, as SoDragger does.
  SbBool setUpConnections(SbBool onoff, SbBool doitalways = FALSE) override;
  /// The picked point that starts a drag: the press chooser's answer when one is installed,
  /// otherwise Coin's (the foremost picked point on the dragger).
  const SoPickedPoint* getPickedPointForStart(SoHandleEventAction* action) override;

  /// Reads a class's geometry: `fileName` from the SoInput search path (SoInput::addDirectoryFirst)
  /// when it is there and defines every name in `partNames`, otherwise `compiledIn` (a warning
  /// names a file that could not be used). The root stays referenced for the process, as Coin's
  /// own dragger defaults do; subclasses call this once, for their first instance.
  static SoNode* readGeometry(const char* fileName, const char* compiledIn, const char* const* partNames,
                              int partCount);
  /// The node DEF'd as `name` inside `root`.
  static SoNode* findGeometry(SoNode* root, const char* name);

  /// Called by subclasses' constructors after SO_KIT_INIT_INSTANCE: shows the inactive part.
  void showActivePart(bool active);
  /// Name of the switch part holding "handle" and "handleActive".
  virtual const char* switchPartName() const { return "handleSwitch"; }

private:
  static void startCB(void* data, SoDragger* dragger);
  static void motionCB(void* data, SoDragger* dragger);
  static void finishCB(void* data, SoDragger* dragger);
  static void translationChangedCB(void* data, SoSensor* sensor);
  void dragStart();
  void drag();
  void dragFinish();

  SoFieldSensor* translationSensor_ = nullptr;
  PressChooser pressChooser_ = nullptr;
  void* pressChooserData_ = nullptr;
  SbLineProjector lineProjector_;
  SbPlaneProjector planeProjector_;
  SbMatrix startLocalToWorld_;
  SbVec3f startLocal_;
  SbVec3f startTranslation_;
  SbVec3f dragDelta_;
};
