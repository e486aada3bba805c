#pragma once
// The options of `shapetf render` (RenderCommand.cpp): the help text and the parser.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace shapetf::cli {

struct RenderOptions {
  std::string volume, tf, network, output;
  bool phantom = false;
  int phantomSize = 128;
  float phantomPsf = 1.0f; // FWHM, voxels
  int width = 512, height = 512;
  int slices = 0;
  std::string mode = "alpha", texture = "3d";
  std::string classification = "preintegrated";
  bool classificationGiven = false;
  float azimuth = 0, elevation = 0;
  bool viewGiven = false, fullHead = false;
  bool shading = false;
  // Which slicer options were given (they override a --network's SoVolumeSlicer only then).
  bool slicesGiven = false, modeGiven = false, textureGiven = false;
  std::string renderer = "slices", backend = "auto";
  float sampleDistance = 1.0f;
  bool rendererGiven = false, sampleDistanceGiven = false, backendGiven = false;
  std::array<std::int64_t, 3> rawDims{{0, 0, 0}};
  std::string rawType = "uint16";
  std::array<float, 3> rawSpacing{{1.0f, 1.0f, 1.0f}};
  /// --interpolation: "linear" or "cubic"; given or not (a --network's node keeps its own).
  std::string interpolation = "cubic";
  bool interpolationGiven = false;
};

/// The help text of `shapetf render --help`.
const char* renderHelp();
/// The options from the command line; throws UsageError naming the option for bad input.
RenderOptions parseRenderOptions(const std::vector<std::string>& args);

} // namespace shapetf::cli
