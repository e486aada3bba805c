#include <ShapeTF/io/VtkScriptWriter.h>

#include <sstream>

namespace shapetf {
namespace {

// A Python string literal: the name may hold quotes or backslashes.
std::string pythonString(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '\\' || c == '"') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

} // namespace

std::string writeVtkScript(const VolumePropertyPreset& p) {
  std::ostringstream s;
  s.precision(17);
  s << "# Transfer function " << pythonString(p.name) << " for VTK, written by `shapetf export --format vtk`.\n"
    << "# build() returns (vtkColorTransferFunction, vtkPiecewiseFunction); volume_property() a\n"
    << "# vtkVolumeProperty with both and the shading below.\n\n"
    << "NAME = " << pythonString(p.name) << "\n"
    << "# (data value, opacity)\nOPACITY_POINTS = [\n";
  for (const auto& o : p.opacity) s << "    (" << o.x << ", " << o.alpha << "),\n";
  s << "]\n# (data value, red, green, blue)\nCOLOR_POINTS = [\n";
  for (const auto& c : p.colors) s << "    (" << c.x << ", " << c.r << ", " << c.g << ", " << c.b << "),\n";
  s << "]\nSHADE = " << (p.shading.shade ? "True" : "False") << "\n"
    << "AMBIENT = " << p.shading.ambient << "\nDIFFUSE = " << p.shading.diffuse << "\nSPECULAR = " << p.shading.specular
    << "\nSPECULAR_POWER = " << p.shading.specularPower << "\n\n\n"
    << "def build():\n"
    << "    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction\n"
    << "    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction\n"
    << "    color = vtkColorTransferFunction()\n"
    << "    color.SetColorSpaceToRGB()\n"
    << "    for x, r, g, b in COLOR_POINTS:\n"
    << "        color.AddRGBPoint(x, r, g, b)\n"
    << "    opacity = vtkPiecewiseFunction()\n"
    << "    for x, a in OPACITY_POINTS:\n"
    << "        opacity.AddPoint(x, a)\n"
    << "    return color, opacity\n\n\n"
    << "def volume_property():\n"
    << "    from vtkmodules.vtkRenderingCore import vtkVolumeProperty\n"
    << "    color, opacity = build()\n"
    << "    prop = vtkVolumeProperty()\n"
    << "    prop.SetColor(color)\n"
    << "    prop.SetScalarOpacity(opacity)\n"
    << "    prop.SetInterpolationTypeToLinear()\n"
    << "    prop.SetShade(SHADE)\n"
    << "    prop.SetAmbient(AMBIENT)\n"
    << "    prop.SetDiffuse(DIFFUSE)\n"
    << "    prop.SetSpecular(SPECULAR)\n"
    << "    prop.SetSpecularPower(SPECULAR_POWER)\n"
    << "    return prop\n";
  return s.str();
}

} // namespace shapetf
