#pragma once
/// \file
/// A volume-rendering preset as 3D Slicer, ParaView and VTK store it: piecewise-linear opacity and
/// colour over data values, plus the lighting of vtkVolumeProperty. The exchange form between the
/// preset files (io/SlicerPresetFile.h, io/ParaviewPresetFile.h, io/VtkScriptWriter.h) and the
/// trapezoid model (io/PresetConversion.h).
///
/// Points are in data units (HU for CT), their positions non-decreasing. Between points the value is
/// linear; left of the first point it is the first value, right of the last the last value (VTK's
/// clamping, on by default in Slicer and ParaView); two points at one position make a step, the
/// position itself taking the later value.

#include <string>
#include <vector>

namespace shapetf {

struct PresetOpacityPoint {
  double x = 0.0;
  double alpha = 0.0;
};

struct PresetColorPoint {
  double x = 0.0;
  double r = 0.0, g = 0.0, b = 0.0;
};

/// vtkVolumeProperty's lighting (Phong); defaults are VTK's.
struct PresetShading {
  bool shade = false;
  double ambient = 0.1;
  double diffuse = 0.7;
  double specular = 0.2;
  double specularPower = 10.0;
};

struct VolumePropertyPreset {
  std::string name;
  std::vector<PresetOpacityPoint> opacity;
  std::vector<PresetColorPoint> colors;
  /// Opacity over gradient magnitude; read and written again, not used by ShapeTF's 1D model.
  std::vector<PresetOpacityPoint> gradientOpacity;
  PresetShading shading;
  /// 0 nearest, 1 linear (vtkVolumeProperty's InterpolationType).
  int interpolation = 1;
  /// ParaView's ColorSpace ("RGB", "Lab", "HSV", "Diverging", ...); ShapeTF interpolates in RGB.
  std::string colorSpace = "RGB";
  /// Things a reader accepted but could not represent exactly, one sentence each.
  std::vector<std::string> warnings;
};

} // namespace shapetf
