#pragma once
/// \file
/// SoTFTriangleDragger: an upward triangle under the global colourbar that moves one colour position.
///
/// Motion, fields and drag protocol: see SoTFDragger. Default motion HORIZONTAL.
///
/// Parts (each replaceable through the catalog or from "SoTFTriangleDragger.iv", see SoTFDragger):
///   - handleSwitch (SoSwitch): shows handle (0) or handleActive (1, while dragged).
///   - handle (SoSeparator): the geometry at rest; default DEF name SoTFTriangleDraggerHandle.
///   - handleActive (SoSeparator): the geometry while dragged; default DEF name SoTFTriangleDraggerHandleActive.
///
/// File format / defaults:
/// \code
/// SoTFTriangleDragger {
///   translation 0 0 0
///   motion HORIZONTAL
/// }
/// \endcode
#include <ShapeTF/draggers/SoTFDragger.h>

/// A triangle under the global colourbar that moves one colour position; see the file description.
class SHAPETF_EXPORT SoTFTriangleDragger : public SoTFDragger {
  typedef SoTFDragger inherited;
  SO_KIT_HEADER(SoTFTriangleDragger);
  SO_KIT_CATALOG_ENTRY_HEADER(handleSwitch);
  SO_KIT_CATALOG_ENTRY_HEADER(handle);
  SO_KIT_CATALOG_ENTRY_HEADER(handleActive);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTFTriangleDragger();

protected:
  ~SoTFTriangleDragger() override;
};
