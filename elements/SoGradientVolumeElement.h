#pragma once
/// \file
/// SoGradientVolumeElement: the gradient magnitude volume (core/GradientVolume.h) of the loaded
/// volume, for the renderers that classify with 2D transfer functions.
///
/// SoGradientVolume sets it after a loader; it holds the gradient by shared pointer together with
/// the value volume and revision it was computed from, so that a renderer uses it only for that
/// volume (and computes its own otherwise). Default: none (NULL), revision 0.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <Inventor/elements/SoReplacedElement.h>

#include <cstdint>
#include <memory>

/// The gradient magnitude of the loaded volume; see the file description.
class SHAPETF_EXPORT SoGradientVolumeElement : public SoReplacedElement {
  SO_ELEMENT_HEADER(SoGradientVolumeElement);

public:
  /// Registers the element with Coin (ShapeTF::init() calls it).
  static void initClass();

  /// Starts a traversal with no gradient.
  void init(SoState* state) override;
  /// Copies the element below, so that a separator keeps it.
  void push(SoState* state) override;

  /// Sets the gradient of `source` (loaded volume revision `sourceRevision`) for what follows `node`.
  static void set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Volume> gradient,
                  std::shared_ptr<const shapetf::Volume> source, std::uint64_t sourceRevision);
  /// The gradient when it was computed from `volume` at `revision`, else NULL.
  static std::shared_ptr<const shapetf::Volume> getGradientOf(SoState* state, const std::shared_ptr<const shapetf::Volume>& volume,
                                                              std::uint64_t revision);

protected:
  ~SoGradientVolumeElement() override;

private:
  std::shared_ptr<const shapetf::Volume> gradient_;
  std::weak_ptr<const shapetf::Volume> source_;
  std::uint64_t sourceRevision_ = 0;
};
