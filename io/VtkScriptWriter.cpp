#include <ShapeTF/io/VtkScriptWriter.h>

#include <sstream>

namespace shapetf {
namespace {

// True when `s` is well-formed UTF-8 as Python's decoder wants it (no overlong forms, no
// surrogates, nothing above U+10FFFF).
bool validUtf8(const std::string& s) {
  auto byte = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = byte(i);
    int extra = 0;
    unsigned char lo = 0x80, hi = 0xbf; // allowed range of the second byte
    if (c < 0x80) extra = 0;
    else if (c >= 0xc2 && c <= 0xdf) extra = 1;
    else if (c >= 0xe0 && c <= 0xef) {
      extra = 2;
      if (c == 0xe0) lo = 0xa0;
      if (c == 0xed) hi = 0x9f;
    } else if (c >= 0xf0 && c <= 0xf4) {
      extra = 3;
      if (c == 0xf0) lo = 0x90;
      if (c == 0xf4) hi = 0x8f;
    } else {
      return false;
    }
    if (extra > 0 && i + extra >= s.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      const unsigned char b = byte(i + k);
      if (k == 1 ? (b < lo || b > hi) : (b >> 6) != 0x2) return false;
    }
    i += 1 + extra;
  }
  return true;
}

// A Python string literal: the name may hold quotes, backslashes, control bytes, and bytes that
// are not UTF-8 (those become '?').
std::string pythonString(const std::string& s) {
  const bool utf8 = validUtf8(s);
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c >= 0x80 && !utf8) {
      out += '?';
    } else if (c == '\\' || c == '"') {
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
