#pragma once
/// \file
/// A preset as a small Python module for VTK: `build()` returns a vtkColorTransferFunction and a
/// vtkPiecewiseFunction with exactly the preset's points (RGB colour space, clamping on, as VTK
/// defaults), `volume_property()` a vtkVolumeProperty with both and the preset's shading. It only
/// imports vtkmodules when those functions are called, so the point lists (OPACITY_POINTS,
/// COLOR_POINTS) can be read without VTK.

#include <ShapeTF/ShapeTFExport.h>
#include <ShapeTF/io/VolumePropertyPreset.h>

#include <string>

namespace shapetf {

/// The Python module text for `preset` (see above).
SHAPETF_EXPORT std::string writeVtkScript(const VolumePropertyPreset& preset);

} // namespace shapetf
