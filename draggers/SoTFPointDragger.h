#pragma once
/// \file
/// SoTFPointDragger: a small square handle for an edge point of a trapezoid (1D or 2D motion).
///
/// Motion, fields and drag protocol: see SoTFDragger. Default motion PLANE.
///
/// Parts (each replaceable through the catalog or from "SoTFPointDragger.iv", see SoTFDragger):
///   - handleSwitch (SoSwitch): shows handle (0) or handleActive (1, while dragged).
///   - handle (SoSeparator): the geometry at rest; default DEF name SoTFPointDraggerHandle.
///   - handleActive (SoSeparator): the geometry while dragged; default DEF name SoTFPointDraggerHandleActive.
///
/// File format / defaults:
/// \code
/// SoTFPointDragger {
///   translation 0 0 0
///   motion PLANE
/// }
/// \endcode
#include <ShapeTF/draggers/SoTFDragger.h>

/// A small square handle for an edge point of a trapezoid; see the file description.
class SHAPETF_EXPORT SoTFPointDragger : public SoTFDragger {
  typedef SoTFDragger inherited;
  SO_KIT_HEADER(SoTFPointDragger);
  SO_KIT_CATALOG_ENTRY_HEADER(handleSwitch);
  SO_KIT_CATALOG_ENTRY_HEADER(handle);
  SO_KIT_CATALOG_ENTRY_HEADER(handleActive);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTFPointDragger();

protected:
  ~SoTFPointDragger() override;
};
