#pragma once
/// \file
/// SoTFVolumeShape: the shape side shared by the volume renderers SoVolumeSlicer and
/// SoVolumeRaycaster (abstract; not created in files).
///
/// A volume node is an SoShape whose geometry is the box of the volume in SoLoadedVolumeElement:
/// centred on the origin, dims * spacing millimetres (shapetf::volumeBox), turned into the patient
/// frame about its centre (shapetf::volumeOrientationMatrix, see SoVolumeOrientationScope), under
/// the current transformation. Without a volume it has no geometry. For Coin's actions:
///   - SoGetBoundingBoxAction: that box (its centre, the origin, as the bounding box centre);
///   - SoCallbackAction: the box's 12 triangles (two per face, counter-clockwise seen from
///     outside, normals outward, texture coordinates the box's [0, 1]^3 corners);
///   - SoRayPickAction: the first sample along the ray inside the box whose LUT opacity passes
///     pickThreshold (core/VolumePick.h: trilinear value, post-classified by the SoLut above,
///     quarter-voxel steps; samples outside active SoClipPlanes are skipped; a hit outside the
///     pick ray's near/far range is dropped). The picked point carries an SoTFVolumeDetail (voxel
///     index, value in data units, RGBA, object and patient positions); its normal faces the ray.
///     With SoPickStyle BOUNDING_BOX the box itself is picked, UNPICKABLE picks nothing; no LUT
///     or a LUT that makes the whole ray transparent picks nothing;
///   - SoGLRenderAction: with SoDrawStyle LINES or POINTS (or SoComplexity type BOUNDING_BOX) the
///     box's edges or corners are drawn in the current base colour (unlit), line width and point
///     size, as opaque geometry, and the volume is not; INVISIBLE draws nothing; FILLED draws the
///     volume after all opaque geometry, so opaque geometry that follows it in the graph is drawn
///     first and hides it where it is in front, the volume compositing over it with the frame's
///     depth. With the transparency types DELAYED_* and SORTED_OBJECT_* (SORTED_OBJECT_BLEND is
///     the default of Coin 4's SoGLRenderAction as measured with SoOffscreenRenderer) Coin draws
///     it with its transparent shapes (SoGLRenderAction::handleTransparency); with SCREEN_DOOR,
///     ADD, BLEND and NONE, where Coin draws transparent shapes in place, the node adds a copy of
///     its path as a delayed path (SoGLRenderAction::addDelayedPath), drawn after the whole
///     traversal. SORTED_LAYERS_BLEND (depth peeling) cannot be exact: Coin draws the scene once
///     per layer into a cleared frame, blends the layers only after the last traversal and draws
///     no delayed paths, so no moment has the whole scene's opaque depth in the buffer while the
///     nearest layer can still take the volume, which is no surface a layer could hold. The
///     volume is drawn in place into every layer: opaque geometry before it in the graph stops
///     it, geometry after it is drawn over it, and since Coin blends the layers with SRC_ALPHA
///     (for straight colours) its premultiplied colour C of opacity A adds up to
///     C (1 - (1 - A)^layers) over the layers (4 by default, COIN_NUM_SORTED_LAYERS_PASSES).
///     Where the GL cannot peel, Coin itself falls back to SORTED_OBJECT_BLEND (with a warning).
///
/// Fields:
///   - pickThreshold (SoSFFloat): the LUT opacity (alpha in [0, 1] of the table, not corrected for
///     a sample distance) at which a pick ray stops; a sample must also have alpha > 0, so 0 picks
///     the first non-transparent sample. In [0, 1]; values outside, and NaN, are clamped (NaN to
///     0) with a warning. Default 0.1.
///
/// File format / defaults (fields of every volume node):
/// \code
///   pickThreshold 0.1
/// \endcode

#include <ShapeTF/ShapeTFExport.h>

#include <Inventor/SbBox3f.h>
#include <Inventor/fields/SoSFFloat.h>
#include <Inventor/nodes/SoShape.h>
#include <Inventor/nodes/SoSubNode.h>

#include <array>

class SoState;

/// The volume's box as a Coin shape, and picking in the classified volume; see the file
/// description.
class SHAPETF_EXPORT SoTFVolumeShape : public SoShape {
  SO_NODE_ABSTRACT_HEADER(SoTFVolumeShape);

public:
  /// Registers the class, SoTFVolumeDetail and the elements the shape reads with the actions
  /// above (called by the derived nodes' initClass()).
  static void initClass();

  /// LUT alpha in [0, 1] at which a pick ray stops (alpha must also be > 0); outside or NaN:
  /// clamped (NaN to 0) with one warning per value. Default 0.1.
  SoSFFloat pickThreshold;

  /// The box with the patient orientation, exactly (an SbXfBox3f); centre the origin.
  void getBoundingBox(SoGetBoundingBoxAction* action) override;
  /// The axis-aligned box around the oriented box in object space; empty without a volume.
  void computeBBox(SoAction* action, SbBox3f& box, SbVec3f& center) override;
  /// The pick in the classified volume described above.
  void rayPick(SoRayPickAction* action) override;

  /// The eight corners of the oriented volume box in object space (corner c: bit 0 = +x, bit 1 =
  /// +y, bit 2 = +z of the unturned box). FALSE, corners untouched, without a volume (or when
  /// the action does not carry SoLoadedVolumeElement).
  static bool getBoxCorners(SoState* state, std::array<SbVec3f, 8>& corners);

protected:
  SoTFVolumeShape();
  ~SoTFVolumeShape() override;

  /// The box's triangles for SoCallbackAction and SoGetPrimitiveCountAction.
  void generatePrimitives(SoAction* action) override;

  /// The first call of a derived node's GLRender: invalidates render caches (the volume is
  /// view-dependent), handles the draw style and the transparency pass as described above and
  /// returns TRUE when the node should draw the volume now.
  bool beginVolumeRender(SoGLRenderAction* action);

private:
  void renderBox(SoGLRenderAction* action, bool points);
  float checkedPickThreshold();
  // The last out-of-range pickThreshold warned about (a pick on every mouse move warns once).
  float warnedThreshold_ = 0.1f;
};
