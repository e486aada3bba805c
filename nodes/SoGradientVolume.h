#pragma once
/// \file
/// SoGradientVolume: the gradient magnitude of the loaded volume and its histograms, for 2D
/// transfer functions (value x gradient magnitude) and their editor.
///
/// Placed after a loader (SoLoadRaw) it reads the volume the loader set (SoLoadedVolumeElement) in
/// each traversal; when that volume or its revision changed since the last traversal it computes
/// the gradient magnitude once (core/GradientVolume.h: central differences in mm, one-sided at the
/// borders, on the CPU with `threads` threads, synchronously in that traversal), publishes the
/// outputs, and sets SoGradientVolumeElement, so that SoVolumeSlicer uploads this gradient instead
/// of computing its own. A change of a bin count recomputes only the histograms.
/// \code
/// DEF Volume SoLoadRaw { }
/// DEF Gradient SoGradientVolume { }
/// SoLut { ... gradientEntries 256  gradientRange 0 600 }
/// SoVolumeSlicer { classification POST }
/// \endcode
///
/// Input fields:
///   - histogramBins (SoSFInt32): bins of `histogram`, 1..65536. Default 256.
///   - jointValueBins, jointGradientBins (SoSFInt32): bins of `jointHistogram` along the value and
///     the gradient axis, 1..4096 each. Defaults 256 and 128.
///   - threads (SoSFInt32): threads of the gradient computation; <= 0 all cores. Default 0.
/// A bin count outside its range is refused with a warning naming it, keeping the previous outputs.
///
/// Output fields, set by the node (flagged default, so a written file holds only the inputs):
///   - gradientUnit (SoSFString): the volume's unit + "/mm" ("HU/mm" for CT; "/mm" when unknown).
///   - magnitudeRange (SoSFVec2f): 0 and the largest magnitude present (data units per mm).
///   - histogram (SoMFFloat), histogramRange (SoSFVec2f): voxel counts of the magnitudes over
///     [0, largest] (core/JointHistogram.h computeGradientHistogram; bins as core/Histogram.h).
///   - jointHistogram (SoMFFloat): value x magnitude counts, jointValueBins * jointGradientBins
///     entries, counts[g * jointValueBins + v] (value fastest, as a 2D LUT), plain counts (log
///     scaling is the editor's); jointValueRange (SoSFVec2f): the volume's data range;
///     jointGradientRange (SoSFVec2f): [0, largest magnitude].
///   - jointSize (SoSFVec2i32): jointValueBins, jointGradientBins of the current jointHistogram.
///
/// File format / defaults:
/// \code
/// SoGradientVolume {
///   histogramBins 256
///   jointValueBins 256
///   jointGradientBins 128
///   threads 0
///   gradientUnit ""
///   magnitudeRange 0 0
///   histogram [ ]
///   histogramRange 0 0
///   jointHistogram [ ]
///   jointValueRange 0 0
///   jointGradientRange 0 0
///   jointSize 0 0
/// }
/// \endcode

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <Inventor/fields/SoMFFloat.h>
#include <Inventor/fields/SoSFInt32.h>
#include <Inventor/fields/SoSFString.h>
#include <Inventor/fields/SoSFVec2f.h>
#include <Inventor/fields/SoSFVec2i32.h>
#include <Inventor/nodes/SoNode.h>
#include <Inventor/nodes/SoSubNode.h>

#include <cstdint>
#include <memory>

/// The gradient magnitude of the loaded volume and its histograms; see the file description.
class SHAPETF_EXPORT SoGradientVolume : public SoNode {
  SO_NODE_HEADER(SoGradientVolume);

public:
  /// Registers the class with Coin (ShapeTF::init() calls it).
  static void initClass();
  /// A node with the defaults of the File format block.
  SoGradientVolume();
  SoGradientVolume(const SoGradientVolume&) = delete;
  SoGradientVolume& operator=(const SoGradientVolume&) = delete;

  /// Bins of `histogram`, 1..65536 (outside: refused with a warning). Default 256.
  SoSFInt32 histogramBins;
  /// Value bins of `jointHistogram`, 1..4096 (outside: refused with a warning). Default 256.
  SoSFInt32 jointValueBins;
  /// Gradient bins of `jointHistogram`, 1..4096 (outside: refused with a warning). Default 128.
  SoSFInt32 jointGradientBins;
  /// Threads of the gradient computation; <= 0 all cores. Default 0.
  SoSFInt32 threads;

  /// Output: the volume's unit + "/mm" ("HU/mm" for CT; "/mm" when unknown).
  SoSFString gradientUnit;
  /// Output: 0 and the largest magnitude present, in data units per mm.
  SoSFVec2f magnitudeRange;
  /// Output: voxel counts of the magnitudes, histogramBins bins over histogramRange.
  SoMFFloat histogram;
  /// Output: [0, largest magnitude], the range `histogram` spans.
  SoSFVec2f histogramRange;
  /// Output: value x magnitude counts, index g * jointValueBins + v (plain counts).
  SoMFFloat jointHistogram;
  /// Output: the volume's data range, the value range `jointHistogram` spans.
  SoSFVec2f jointValueRange;
  /// Output: [0, largest magnitude], the gradient range `jointHistogram` spans.
  SoSFVec2f jointGradientRange;
  /// Output: jointValueBins and jointGradientBins of the current jointHistogram.
  SoSFVec2i32 jointSize;

  /// What a traversal does with the loaded volume `volume` at `revision`: computes the gradient
  /// when they differ from the last ones (NULL clears it), and the histograms when needed.
  void update(const std::shared_ptr<const shapetf::Volume>& volume, std::uint64_t revision);
  /// The gradient magnitude of the last volume (NULL before one).
  std::shared_ptr<const shapetf::Volume> getGradient() const { return gradient_; }

  /// Updates from the loaded volume and sets SoGradientVolumeElement (every action that has it).
  void doAction(SoAction* action) override;
  /// As doAction().
  void GLRender(SoGLRenderAction* action) override;
  /// As doAction().
  void callback(SoCallbackAction* action) override;
  /// Marks the histograms for a rebuild when a bin count changed.
  void notify(SoNotList* list) override;

protected:
  ~SoGradientVolume() override;

private:
  bool isOutput(const SoField* field) const;
  void publishHistograms();

  std::shared_ptr<const shapetf::Volume> gradient_;
  std::shared_ptr<const shapetf::Volume> source_;
  std::uint64_t sourceRevision_ = 0;
  bool histogramsStale_ = true;
  bool publishing_ = false;
};
