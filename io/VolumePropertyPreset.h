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

/// One point of a piecewise-linear opacity (scalar opacity or gradient opacity).
struct PresetOpacityPoint {
  double x = 0.0;     ///< Position in data units (HU for CT; data units per mm for gradient opacity).
  double alpha = 0.0; ///< Opacity at x, in [0, 1] (vtkPiecewiseFunction's value).
};

/// One point of the piecewise-linear colour transfer (vtkColorTransferFunction's RGB point).
struct PresetColorPoint {
  double x = 0.0; ///< Position in data units (HU for CT).
  double r = 0.0; ///< Red at x, in [0, 1].
  double g = 0.0; ///< Green at x, in [0, 1].
  double b = 0.0; ///< Blue at x, in [0, 1].
};

/// vtkVolumeProperty's lighting (Phong); defaults are VTK's. Carried through reading and writing;
/// ShapeTF's renderers do not use it.
struct PresetShading {
  bool shade = false;          ///< Whether VTK shades the volume. Default false.
  double ambient = 0.1;        ///< Ambient coefficient, finite and >= 0. Default 0.1.
  double diffuse = 0.7;        ///< Diffuse coefficient, finite and >= 0. Default 0.7.
  double specular = 0.2;       ///< Specular coefficient, finite and >= 0. Default 0.2.
  double specularPower = 10.0; ///< Specular exponent, finite and >= 0. Default 10.
};

/// A preset as read from or written to a preset file. Plain data: the readers and importPreset()
/// check it (io/PresetValidation.h: at least one opacity and one colour point, every number
/// finite, positions non-decreasing, opacities and colour components in [0, 1]).
struct VolumePropertyPreset {
  /// The preset's name (Slicer's name attribute, ParaView's Name); used in messages.
  std::string name;
  /// Scalar opacity over data values, positions non-decreasing.
  std::vector<PresetOpacityPoint> opacity;
  /// Colour over data values, positions non-decreasing.
  std::vector<PresetColorPoint> colors;
  /// Opacity over gradient magnitude; read and written again, not used by ShapeTF's 1D model.
  std::vector<PresetOpacityPoint> gradientOpacity;
  /// The lighting, kept for writing the preset again.
  PresetShading shading;
  /// 0 nearest, 1 linear (vtkVolumeProperty's InterpolationType); Slicer files with another value
  /// are refused by their reader. Default 1.
  int interpolation = 1;
  /// ParaView's ColorSpace ("RGB", "Lab", "HSV", "Diverging", ...); ShapeTF interpolates in RGB
  /// (the ParaView reader warns for other spaces). Default "RGB".
  std::string colorSpace = "RGB";
  /// Things a reader accepted but could not represent exactly, one sentence each.
  std::vector<std::string> warnings;
};

} // namespace shapetf
