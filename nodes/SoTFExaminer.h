#pragma once
/// \file
/// SoTFExaminer: examiner-style camera control as a node in the scene (thesis 4.1.2, Figure 4.5:
/// SoRadExaminer and SoRadKeyRemoteExaminer), so that a 3D view inside an SoTFViewportGroup
/// region can be rotated and zoomed with the mouse and the keys while the 2D editor beside it
/// keeps its own fixed camera.
///
/// It handles the events that reach it (SoHandleEventAction; inside a viewport group only those
/// over its region) and moves the camera in `camera` around the focal point (the point
/// focalDistance in front of the camera). Events it uses are marked handled.
///   - Mouse: button 1 pressed and moved orbits: horizontal motion turns about the camera's up
///     axis, vertical motion about its right axis, rotationSpeed degrees per pixel. The wheel
///     (buttons 4 and 5) zooms by zoomFactor per step.
///   - Keys: Left/Right turn about the up axis, Up/Down about the right axis, rotationStep degrees
///     per press; + (also = and keypad +) zooms in, - (also keypad -) zooms out, by zoomFactor.
/// Zoom: an SoOrthographicCamera's height is divided (in) or multiplied (out) by the factor; any
/// other camera moves along its view direction so that the focal distance is divided or
/// multiplied (position moves, the focal point stays). Results are limited to [1e-4, 1e6].
///
/// Fields:
///   - camera (SoSFNode): the SoCamera to move. NULL or another type: events pass through (one
///     warning per node). Default NULL.
///   - rotationStep (SoSFFloat): degrees per key press, finite. Default 10.
///   - rotationSpeed (SoSFFloat): degrees per pixel of mouse motion, finite. Default 0.5.
///   - zoomFactor (SoSFFloat): factor per key press or wheel step, > 1 (otherwise zoom does
///     nothing, with a warning). Default 1.25.
///   - enableMouse, enableKeys (SoSFBool): which events it uses. Defaults TRUE, TRUE.
///   - interacting (SoSFBool, output): TRUE from a button-1 press to its release. Connect it to a
///     switch (`whichChild = USE Ex.interacting` selects child 1 while interacting) or to
///     SoVolumeSlicer::interacting for lower quality while the user rotates. Default FALSE.
///
/// File format / defaults:
/// \code
/// SoTFExaminer {
///   camera NULL
///   rotationStep 10
///   rotationSpeed 0.5
///   zoomFactor 1.25
///   enableMouse TRUE
///   enableKeys TRUE
///   interacting FALSE
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbLinear.h>
#include <Inventor/fields/SoSFBool.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/fields/SoSFNode.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <string>

class SoCamera;

/// Examiner-style camera control as a node (thesis 4.1.2); see the file description.
class SHAPETF_EXPORT SoTFExaminer : public SoNode {
  SO_NODE_HEADER(SoTFExaminer);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTFExaminer();
  SoTFExaminer(const SoTFExaminer&) = delete;
  SoTFExaminer& operator=(const SoTFExaminer&) = delete;

  /// The SoCamera to move; NULL or another type lets events pass. Default NULL.
  SoSFNode camera;
  /// Degrees per arrow-key press, finite. Default 10.
  SoSFFloat rotationStep;
  /// Degrees per pixel of button-1 mouse motion, finite. Default 0.5.
  SoSFFloat rotationSpeed;
  /// Zoom factor per key press or wheel step, > 1. Default 1.25.
  SoSFFloat zoomFactor;
  /// Whether mouse events are used. Default TRUE.
  SoSFBool enableMouse;
  /// Whether key events are used. Default TRUE.
  SoSFBool enableKeys;
  /// Output: TRUE from a button-1 press to its release. Default FALSE.
  SoSFBool interacting;

  /// Turns the camera about its own up (yaw) and right (pitch) axes through the focal point,
  /// in degrees. Does nothing without a camera.
  void orbit(float yawDegrees, float pitchDegrees);
  /// Zooms in by `factor` (> 1 in, < 1 out) as described above.
  void zoom(float factor);

  /// Orbits or zooms on the mouse and key events that reach it and marks them handled.
  void handleEvent(SoHandleEventAction* action) override;

protected:
  ~SoTFExaminer() override;

private:
  SoCamera* getCamera();
  void warnOnce(const std::string& message);

  bool dragging_ = false;
  SbVec2s lastPosition_;
  std::string warned_;
};
