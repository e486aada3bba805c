#pragma once
/// \file
/// SoTFScrollBarDragger: the thumb of the editor's scroll bar (thesis 4.2.3), a rectangle of
/// thumbSize whose lower-left corner sits at `translation`; dragged horizontally.
///
/// Motion, translation and the drag protocol: see SoTFDragger. Default motion HORIZONTAL.
///
/// Fields (besides SoTFDragger's):
///   - thumbSize (SoSFVec2f): width and height of the thumb, local units. Default 1 0.03.
///
/// Parts:
///   - thumbScale (SoScale): scales the unit-square geometry to thumbSize (not to be set).
///   - handleSwitch (SoSwitch): shows handle (0) or handleActive (1, while dragged).
///   - handle, handleActive (SoSeparator): geometry over the unit square [0,1]x[0,1]; default DEF
///     names SoTFScrollBarDraggerHandle and SoTFScrollBarDraggerHandleActive, read from
///     "SoTFScrollBarDragger.iv" (see SoTFDragger).
///
/// File format / defaults:
/// \code
/// SoTFScrollBarDragger {
///   translation 0 0 0
///   motion HORIZONTAL
///   thumbSize 1 0.03
/// }
/// \endcode
#include <ShapeTF/draggers/SoTFDragger.h>

#include <Inventor/fields/SoSFVec2f.h>

/// The thumb of the editor's scroll bar; see the file description.
class SHAPETF_EXPORT SoTFScrollBarDragger : public SoTFDragger {
  typedef SoTFDragger inherited;
  SO_KIT_HEADER(SoTFScrollBarDragger);
  SO_KIT_CATALOG_ENTRY_HEADER(thumbScale);
  SO_KIT_CATALOG_ENTRY_HEADER(handleSwitch);
  SO_KIT_CATALOG_ENTRY_HEADER(handle);
  SO_KIT_CATALOG_ENTRY_HEADER(handleActive);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoTFScrollBarDragger();

  /// Width and height of the thumb, local units. Default 1 0.03.
  SoSFVec2f thumbSize;

protected:
  ~SoTFScrollBarDragger() override;
  /// As SoTFDragger; also keeps the part thumbScale equal to thumbSize.
  SbBool setUpConnections(SbBool onoff, SbBool doitalways = FALSE) override;

private:
  static void sizeChangedCB(void* data, SoSensor* sensor);
  SoFieldSensor* sizeSensor_ = nullptr;
};
