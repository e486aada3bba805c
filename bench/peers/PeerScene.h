#pragma once
// The scene of peer_shapetf: a loaded volume, a TF file through SoLUT1D and SoLut (thesis Figure
// 4.4, as `shapetf render` builds it), an orbit camera, and one ShapeTF volume renderer chosen by
// name. The renderer table is the only place that knows the nodes: "slicer" is SoVolumeSlicer with
// one view-aligned slice per sample distance; "raycast" is SoVolumeRaycaster (backend AUTO) where this
// build has it, "raycast-cpu" and "raycast-gpu" the same node with its backend forced,
// "raycast-unrefined" the same with edgeRefinement 1 (one sample per step, as VTK's mappers);
// "slicer-post" is the slicer with classification POST where the node has that field.

#include <ShapeTF/core/Volume.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>

class SoAction;
class SoCallback;
class SoLUT1D;
class SoNode;
class SoSeparator;
class SoTFParams1D;

// bench/CMakeLists.txt sets PEER_HAVE_RAYCASTER=1 where nodes/SoVolumeRaycaster.h exists (a compile
// definition rather than __has_include, so that a compiler cache notices when the node appears).
#ifndef PEER_HAVE_RAYCASTER
#define PEER_HAVE_RAYCASTER 0
#endif
#if PEER_HAVE_RAYCASTER
#define PEER_RENDERER_NAMES "slicer, slicer-post, raycast, raycast-cpu, raycast-gpu, raycast-unrefined"
#else
#define PEER_RENDERER_NAMES "slicer, slicer-post (SoVolumeRaycaster is not in this build)"
#endif

namespace peers {

struct SceneOptions {
  std::string volume;  // a file for shapetf::loadVolume, or empty with phantomSize > 0
  int phantomSize = 0;
  std::array<std::int64_t, 3> rawDims{{0, 0, 0}};
  std::string rawType = "uint16";
  std::array<float, 3> rawSpacing{{1.0f, 1.0f, 1.0f}};
  bool valueOffsetGiven = false;
  float valueOffset = 0.0f;
  std::string tf;
  std::string renderer = "slicer";
  float sampleDistance = 1.0f;  // voxels of the smallest spacing
  bool shading = false;
};

bool knownRenderer(const std::string& name);

class PeerScene {
public:
  /// Loads the volume and the TF and builds the scene; throws shapetf::Error naming the file.
  explicit PeerScene(const SceneOptions& options);
  ~PeerScene();
  PeerScene(const PeerScene&) = delete;
  PeerScene& operator=(const PeerScene&) = delete;

  SoNode* root() const;
  const shapetf::Volume& volume() const { return *volume_; }
  double loadMilliseconds() const { return loadMs_; }
  /// Puts the orbit camera at azimuth/elevation and sets the renderer's sampling for that view.
  void setView(float azimuthDegrees, float elevationDegrees, int width, int height);
  /// Samples along the current view (slices for the slicer, steps across the box for a ray caster).
  int samplesAlongView() const { return samples_; }
  /// The benchmark's TF edit: the first trapezoid's height times 0.8.
  void changeTf();
  /// The TF description as an .iv file (for `shapetf lut` on the VTK side).
  std::string writeTf() const;
  /// The node's class, and for the ray caster the backend that drew the last frame.
  std::string nodeName() const;
  /// GL_RENDERER of the context of the last frame ("" before the first frame).
  const std::string& glRenderer() const { return glRenderer_; }

private:
  static void perFrame(void* data, SoAction* action);

  SceneOptions options_;
  std::shared_ptr<const shapetf::Volume> volume_;
  double loadMs_ = 0.0;
  SoSeparator* root_ = nullptr;
  SoSeparator* tfRoot_ = nullptr;
  SoTFParams1D* params_ = nullptr;
  SoLUT1D* engine_ = nullptr;
  SoNode* renderer_ = nullptr;
  int samples_ = 0;
  std::string glRenderer_;
};

} // namespace peers
