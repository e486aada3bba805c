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

class SHAPETF_EXPORT SoLoadedVolumeElement : public SoReplacedElement {
  SO_ELEMENT_HEADER(SoLoadedVolumeElement);

public:
  static void initClass();

  void init(SoState* state) override;
  void push(SoState* state) override;

  static void set(SoState* state, SoNode* node, std::shared_ptr<const shapetf::Volume> volume,
                  std::uint64_t revision);
  /// The current volume, NULL when no loader set one.
  static std::shared_ptr<const shapetf::Volume> getVolume(SoState* state);
  static std::uint64_t getRevision(SoState* state);

protected:
  ~SoLoadedVolumeElement() override;

private:
  std::shared_ptr<const shapetf::Volume> volume_;
  std::uint64_t revision_ = 0;
};
