#pragma once
/// \file
/// SoLoadedVolumeElement: the volume that volume nodes below a loader render.
///
/// A loader node (SoLoadRaw) sets it in its doAction(); renderers (SoVolumeSlicer) read it. It
/// holds the plain shapetf::Volume by shared pointer, never the node, so the renderer depends only
/// on the data; `revision` changes whenever the loader's voxels change, so that a renderer can keep
/// per-context textures until then. Default: no volume (NULL), revision 0.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/core/Volume.h>

#include <Inventor/elements/SoReplacedElement.h>

#include <cstdint>
#include <memory>

/// The volume that renderers after a loader (SoLoadRaw) draw; see the file description.
class SHAPETF_EXPORT SoLoadedVolumeElement : public SoReplacedElement {
  SO_ELEMENT_HEADER(SoLoadedVolumeElement);

public:
  /// Registers the element with Coin (ShapeTF::init() calls it).
  static void initClass();

  /// Starts a traversal with no volume (NULL) and revision 0.
  void init(SoState* state) override;
  /// Copies the volume and revision of the element below, so that a separator keeps them.
  void push(SoState* state) override;

  /// Sets the volume (NULL for none) and its revision for what follows `node` in the traversal.
  static void set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Volume> volume,
                  std::uint64_t revision);
  /// The current volume, NULL when no loader set one.
  static std::shared_ptr<const shapetf::Volume> getVolume(SoState* state);
  /// Changes whenever the current volume's voxels change; 0 without one.
  static std::uint64_t getRevision(SoState* state);

protected:
  ~SoLoadedVolumeElement() override;

private:
  std::shared_ptr<const shapetf::Volume> volume_;
  std::uint64_t revision_ = 0;
};
