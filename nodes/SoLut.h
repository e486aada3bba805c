#pragma once
/// \file
/// SoLut: the volume renderer's lookup table (thesis 4.3, SoRadLut), connected from SoLUT1D as
/// in thesis Figure 4.4:
/// \code
/// DEF LUT1D SoLUT1D { params USE TF bitsUsed 12 }
/// SoLut {
///   arrayColor = USE LUT1D.arrayColor
///   arrayAlpha = USE LUT1D.arrayAlpha
///   bitsUsed = USE TF.bitsUsed
///   dataRange = USE TF.dataRange
/// }
/// \endcode
/// It sets SoLutElement for the renderers that follow it (SoVolumeSlicer), as a plain table, in
/// SoGLRenderAction, SoCallbackAction and the pick actions (SoRayPickAction: the volume nodes pick
/// in the classified volume); the
/// table is rebuilt only when a field changes, and its revision then changes (so a renderer
/// re-uploads only its LUT texture, never the volume).
///
/// Fields:
///   - inputMode (SoSFEnum InputMode): where the table comes from. ARRAY (the only mode, as the
///     thesis uses it): from arrayColor and arrayAlpha. Default ARRAY.
///   - arrayColor (SoMFColor): entry colours, components in [0,1] (values outside are clamped).
///     Default empty.
///   - arrayAlpha (SoMFFloat): entry opacities in [0,1] for a layer one voxel thick (the
///     renderer corrects them for its slice distance); values outside are clamped, NaN counts as 0,
///     both with a warning. Default empty.
///   - bitsUsed (SoSFInt32): the data's bits; the arrays are expected to hold 2^bitsUsed entries.
///     Other lengths are used as they are, with a warning naming both numbers. In [1, 16].
///     Default 12.
///   - dataRange (SoSFVec2f): data values (HU for CT) of entry 0 and of the end of the last entry,
///     as SoTFParams1D::dataRange: entry i stands for min + i / N * (max - min). Must be finite with
///     min < max, otherwise the table is not used (warning). Default -1024 3072.
///   - gradientEntries (SoSFInt32): M, the gradient-magnitude entries of a 2D table (value x
///     gradient magnitude, core/Classification2D.h). 1 (the default) is the 1D table; M > 1 means
///     the arrays hold N * M entries, N = 2^bitsUsed, entry (v, g) at index g * N + v (value
///     fastest, SoLUT2D's layout). A length that is a multiple of M but not N * M is used as
///     length / M value entries (warning naming both numbers); one that is no multiple of M gives
///     no table (warning). In [1, 4096]: values outside are taken as 1, with a warning.
///   - gradientRange (SoSFVec2f): magnitudes (data units per mm, HU/mm for CT) that the gradient
///     axis spans: row g stands for min + (g + 0.5) / M * (max - min). Must be finite with
///     min < max, otherwise the 2D table is not used (warning) and renderers classify with its
///     value envelope. Ignored for M = 1. Default 0 1000.
/// With a 2D table the node's table (getTable()) holds the value envelope in its 1D entries and the
/// 2D table in Classification::gradientTable.
/// With empty arrays, or colour and alpha arrays of different lengths (the shorter length is used,
/// with a warning), see above; no table at all means the renderer draws nothing.
///
/// File format / defaults:
/// \code
/// SoLut {
///   inputMode ARRAY
///   arrayColor [ ]
///   arrayAlpha [ ]
///   bitsUsed 12
///   dataRange -1024 3072
///   gradientEntries 1
///   gradientRange 0 1000
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Classification.h>

#include <Inventor/fields/SoMFColor.h>
#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFEnum.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFVec2f.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

/// The volume renderer's lookup table (thesis 4.3, SoRadLut); see the file description.
class SHAPETF_EXPORT SoLut : public SoNode {
  SO_NODE_HEADER(SoLut);

public:
  /// Where the table comes from: ARRAY, arrayColor and arrayAlpha.
  enum InputMode { ARRAY };

  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  SoLut();

  /// Where the table comes from (InputMode). Default ARRAY.
  SoSFEnum inputMode;
  /// Entry colours, components in [0,1] (clamped). Default empty.
  SoMFColor arrayColor;
  /// Entry opacities in [0,1] for a layer one voxel thick (clamped; NaN counts as 0). Default empty.
  SoMFFloat arrayAlpha;
  /// Bits of the data; the arrays should hold 2^bitsUsed entries. In [1, 16]. Default 12.
  SoSFInt32 bitsUsed;
  /// Data values of entry 0 and of the end of the last entry; finite, min < max. Default -1024 3072.
  SoSFVec2f dataRange;
  /// Gradient-magnitude entries M of a 2D table; 1 = 1D. In [1, 4096]. Default 1.
  SoSFInt32 gradientEntries;
  /// Magnitudes (HU/mm) the gradient axis spans; finite, min < max. Default 0 1000.
  SoSFVec2f gradientRange;

  /// The table the fields describe now (NULL when they describe none); rebuilt only after a change.
  std::shared_ptr<const shapetf::Classification> getTable();
  /// Changes whenever the table's contents may have changed.
  std::uint64_t getRevision();

  /// Sets SoLutElement for the nodes that follow (every action that has the element).
  void doAction(SoAction* action) override;
  /// As doAction().
  void GLRender(SoGLRenderAction* action) override;
  /// As doAction().
  void callback(SoCallbackAction* action) override;
  /// As doAction() (SoRayPickAction reaches it through SoNode::rayPick()).
  void pick(SoPickAction* action) override;
  /// Marks the table for a rebuild when a field changed.
  void notify(SoNotList* list) override;

protected:
  ~SoLut() override;

private:
  void rebuild();
  // The 2D part of rebuild(): the table from the arrays as a 2D table, or NULL; appends warnings.
  std::shared_ptr<const shapetf::Classification> rebuild2D(const std::vector<shapetf::Rgb>& colors,
                                                          const std::vector<float>& alpha, std::string& warnings);

  std::shared_ptr<const shapetf::Classification> table_;
  std::uint64_t revision_ = 0;
  bool stale_ = true;
  std::string lastWarnings_;
};
