#pragma once
/// \file
/// SoTFViewportGroup: a group that lays its children out side by side in one window, each in its
/// own part of the viewport, and sends mouse and keyboard events to the child under the mouse
/// (thesis 4.1.2, Figure 4.5, SoRadViewportGroup). The advanced networks use it to show the 2D TF
/// editor (under an orthographic camera) and the 3D volume view in one render area.
///
/// Traversal: child i is traversed in region i of the current viewport, with the state pushed
/// before and popped after, so no property, camera or transform of one child reaches another
/// (each child acts like an SoSeparator). Inside the child, SoViewportRegionElement is the region:
/// cameras take their aspect ratio from it, GL rendering maps into it (glViewport; wide lines at
/// a region's edge can bleed a pixel over it), and positions are
/// region-relative wherever Coin normalizes them (SoEvent::getNormalizedPosition() with the
/// element, SoRayPickAction's ray, draggers' projectors). Event positions themselves stay window
/// pixels from the bottom left, as Coin defines them.
///
/// Events (SoHandleEventAction): an event goes to the one child whose region contains the event's
/// position (for keyboard events the position of the mouse when the key was pressed); where
/// regions overlap, the last such child; outside every region, to none. Picks made while that
/// child handles the event (SoHandleEventAction::getPickedPoint(), which draggers use) see only
/// that child. A dragger that grabs the events (SoHandleEventAction::setGrabber()) gets them
/// straight from the action until it lets go, so a drag that leaves its region still ends in its
/// dragger, measured in its region. A pick applied from outside event handling (an application's
/// own SoRayPickAction) is sent to every child, each in its region; make such picks on a child's
/// path when the regions matter. Bounding boxes and the callback action traverse every child in
/// its region; SoGetMatrixAction sees only the child on its path; other actions (search, write)
/// see the plain group.
///
/// Fields:
///   - regions (SoMFVec4f): one (x, y, width, height) per child, as fractions of the viewport
///     (0 0 1 1 is all of it), origin at the bottom left. A child needs x >= 0, y >= 0,
///     width > 0, height > 0, x + width <= 1 and y + height <= 1 (1e-6 tolerance), all finite;
///     a child whose region breaks that, or which has no entry, is not traversed, with one warning
///     (SoDebugError) per child and value. Entries beyond the children are ignored. Empty (the
///     default): the children share the viewport in equal columns, left to right.
///
/// File format / defaults:
/// \code
/// SoTFViewportGroup {
///   regions [ ]
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/fields/SoMFVec4f.h>
#include <Inventor/nodes/SoGroup.h>
#include <Inventor/nodes/SoSubNode.h>

#include <set>
#include <string>

/// A group that gives each child its own region of the viewport; see the file description.
class SHAPETF_EXPORT SoTFViewportGroup : public SoGroup {
  SO_NODE_HEADER(SoTFViewportGroup);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  /// A group with no regions (its children get none until `regions` is set).
  SoTFViewportGroup();
  SoTFViewportGroup(const SoTFViewportGroup&) = delete;
  SoTFViewportGroup& operator=(const SoTFViewportGroup&) = delete;

  /// One (x, y, width, height) per child, fractions of the viewport from the bottom left. Default [ ].
  SoMFVec4f regions;

  /// The pixel region of child `index` inside `viewport` (whose origin may be non-zero). Returns
  /// false when the child gets no region (no entry, an invalid one, index out of range); `problem`
  /// then says why.
  bool getChildViewport(int index, const SbViewportRegion& viewport, SbViewportRegion& result,
                        std::string* problem = nullptr) const;

  /// The child whose region contains `pixel` (window pixels, bottom left origin), -1 for none.
  int getChildAt(const SbVec2s& pixel, const SbViewportRegion& viewport) const;

  /// The child that received the last event handled by this group, -1 when it went to none.
  int getLastEventChild() const { return lastEventChild_; }

  /// Renders each child in its region (SoViewportRegionElement set to it).
  void GLRender(SoGLRenderAction* action) override;
  /// As GLRender().
  void GLRenderBelowPath(SoGLRenderAction* action) override;
  /// As GLRender(), for the children on the path.
  void GLRenderInPath(SoGLRenderAction* action) override;
  /// As GLRender().
  void GLRenderOffPath(SoGLRenderAction* action) override;
  /// Traverses every child in its region.
  void callback(SoCallbackAction* action) override;
  /// Traverses every child in its region.
  void getBoundingBox(SoGetBoundingBoxAction* action) override;
  /// Sends the event to the child whose region holds its position (see getLastEventChild()).
  void handleEvent(SoHandleEventAction* action) override;
  /// While a child handles an event, picks in that child only; otherwise in every child, each in its region.
  void rayPick(SoRayPickAction* action) override;
  /// As rayPick().
  void pick(SoPickAction* action) override;
  /// Traverses only the child on the action's path.
  void getMatrix(SoGetMatrixAction* action) override;

protected:
  ~SoTFViewportGroup() override;

private:
  /// Traverses the children (all, or only `onlyChild` when >= 0), each in its region.
  void traverseInRegions(SoAction* action, int onlyChild);
  void warnOnce(const std::string& message) const;

  int lastEventChild_ = -1;
  int pickChild_ = -1;
  mutable std::set<std::string> warned_;
};
