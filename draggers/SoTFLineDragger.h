#pragma once
/// \file
/// SoTFLineDragger: a line segment that is dragged as a whole (a slope or the plateau of a
/// trapezoid, thesis Figure 4.7). The segment runs from point0 to point1 in the dragger's local
/// space, that is relative to `translation`.
///
/// Motion, translation and the drag protocol: see SoTFDragger. Default motion PLANE.
///
/// Fields (besides SoTFDragger's):
///   - point0, point1 (SoSFVec3f): the segment's ends, local units. Defaults 0 0 0 and 1 0 0.
///
/// Parts:
///   - lineCoords (SoCoordinate3): the two ends, kept equal to point0/point1 (not to be set).
///   - handleSwitch (SoSwitch): shows handle (0) or handleActive (1, while dragged).
///   - handle, handleActive (SoSeparator): geometry that draws the segment from the inherited
///     coordinates (an SoLineSet with numVertices 2); default DEF names SoTFLineDraggerHandle and
///     SoTFLineDraggerHandleActive, read from "SoTFLineDragger.iv" (see SoTFDragger). The default
///     `handle` sets no colour or line width: it uses what the scene sets before the dragger.
///
/// File format / defaults:
/// \code
/// SoTFLineDragger {
///   translation 0 0 0
///   motion PLANE
///   point0 0 0 0
///   point1 1 0 0
/// }
/// \endcode
#include <ShapeTF/draggers/SoTFDragger.h>

/// A line segment handle for an edge of a trapezoid; see the file description.
class SHAPETF_EXPORT SoTFLineDragger : public SoTFDragger {
  typedef SoTFDragger inherited;
  SO_KIT_HEADER(SoTFLineDragger);
  SO_KIT_CATALOG_ENTRY_HEADER(lineCoords);
  SO_KIT_CATALOG_ENTRY_HEADER(handleSwitch);
  SO_KIT_CATALOG_ENTRY_HEADER(handle);
  SO_KIT_CATALOG_ENTRY_HEADER(handleActive);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTFLineDragger();

  /// First end of the segment, local units. Default 0 0 0.
  SoSFVec3f point0;
  /// Second end of the segment, local units. Default 1 0 0.
  SoSFVec3f point1;

protected:
  ~SoTFLineDragger() override;
  /// As SoTFDragger; also keeps the part lineCoords equal to point0 and point1.
  SbBool setUpConnections(SbBool onoff, SbBool doitalways = FALSE) override;

private:
  static void pointsChangedCB(void* data, SoSensor* sensor);
  SoFieldSensor* point0Sensor_ = nullptr;
  SoFieldSensor* point1Sensor_ = nullptr;
};
