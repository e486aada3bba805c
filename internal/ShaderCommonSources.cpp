#include <ShapeTF/internal/ShaderCommonSources.h>

namespace shapetf::internal::commonglsl {

// The uniforms these functions read are declared here once (GLSL refuses a second declaration);
// the programs set them by the same names as before. A program that never calls a function (the
// 2D slicing path and `volume`) leaves its uniforms inactive, so their locations stay -1.
const char* const kCommonFragment = R"(
uniform sampler2D lut;
uniform int lutWidth;
uniform vec4 lighting;
uniform sampler3D volume;

// core/RayCastView.cpp's per-pixel hash: both renderers jitter a pixel by the same offset.
float jitterOffset(ivec2 p) {
  uint h = uint(p.x) * 1973u + uint(p.y) * 9277u + 26699u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) * (1.0 / 16777216.0);
}

// The LUT is wrapped into rows of lutWidth texels (a 1D texture would cap its size).
vec4 lutEntry(int i) { return texelFetch(lut, ivec2(i % lutWidth, i / lutWidth), 0); }

// Ambient + diffuse + specular (lighting = ambient, diffuse, specular, shininess) of a
// premultiplied colour with opacity a, from nl = |cos| between gradient and view ray (two-sided:
// CT gradients point either way across a boundary); kept within the opacity.
vec3 shade(vec3 rgb, float a, float nl) {
  float light = lighting.x + lighting.y * nl;
  float spec = lighting.z * pow(nl, lighting.w);
  return min(rgb * light + vec3(spec * a), vec3(a));
}

#ifdef CUBIC
// The cubic B-spline of core/CubicSampling.h from 8 trilinear fetches (two per axis: a pair of
// same-signed weights w_k, w_k+1 is one linear fetch at fraction w_k+1 / (w_k + w_k+1) past voxel
// k, times their sum); clamp-to-edge gives the border. The derivative weights pair up alike, so
// the analytic gradient costs 8 fetches per axis too. Each program defines the two conversions
// between texture coordinates and voxel units from the uniforms it already has.
vec3 cubicToVoxels(vec3 t);
vec3 cubicToTexture(vec3 v);
float fetch8(vec3 g0, vec3 g1, vec3 h0, vec3 h1) {
  return g0.z * (g0.y * (g0.x * texture(volume, h0).r + g1.x * texture(volume, vec3(h1.x, h0.y, h0.z)).r) +
                 g1.y * (g0.x * texture(volume, vec3(h0.x, h1.y, h0.z)).r + g1.x * texture(volume, vec3(h1.x, h1.y, h0.z)).r)) +
         g1.z * (g0.y * (g0.x * texture(volume, vec3(h0.x, h0.y, h1.z)).r + g1.x * texture(volume, vec3(h1.x, h0.y, h1.z)).r) +
                 g1.y * (g0.x * texture(volume, vec3(h0.x, h1.y, h1.z)).r + g1.x * texture(volume, h1).r));
}
void cubicTaps(vec3 t, out vec3 i, out vec3 a) {
  vec3 u = cubicToVoxels(t) - 0.5;
  i = floor(u);
  a = u - i;
}
void valueTaps(vec3 i, vec3 a, out vec3 g0, out vec3 g1, out vec3 h0, out vec3 h1) {
  vec3 b = 1.0 - a, a2 = a * a, a3 = a2 * a;
  vec3 w0 = b * b * b / 6.0, w1 = (3.0 * a3 - 6.0 * a2 + 4.0) / 6.0, w3 = a3 / 6.0;
  vec3 w2 = 1.0 - w0 - w1 - w3;
  g0 = w0 + w1;
  g1 = w2 + w3;
  h0 = cubicToTexture(i - 0.5 + w1 / g0);
  h1 = cubicToTexture(i + 1.5 + w3 / g1);
}
void derivativeTaps(vec3 i, vec3 a, out vec3 g0, out vec3 g1, out vec3 h0, out vec3 h1) {
  vec3 b = 1.0 - a, a2 = a * a;
  vec3 d1 = 0.5 * (3.0 * a2 - 4.0 * a), d3 = 0.5 * a2;
  g0 = -0.5 * b * b + d1; // d0 + d1 <= -1/2
  g1 = -g0;
  h0 = cubicToTexture(i - 0.5 + d1 / g0);
  h1 = cubicToTexture(i + 1.5 + d3 / g1);
}
// The spline's value at texture coordinate t, in texel units.
float cubicValue(vec3 t) {
  vec3 i, a, g0, g1, h0, h1;
  cubicTaps(t, i, a);
  valueTaps(i, a, g0, g1, h0, h1);
  return fetch8(g0, g1, h0, h1);
}
// The spline's analytic derivative per voxel, in texel units.
vec3 cubicDerivative(vec3 t) {
  vec3 i, a, g0, g1, h0, h1, e0, e1, k0, k1;
  cubicTaps(t, i, a);
  valueTaps(i, a, g0, g1, h0, h1);
  derivativeTaps(i, a, e0, e1, k0, k1);
  return vec3(fetch8(vec3(e0.x, g0.yz), vec3(e1.x, g1.yz), vec3(k0.x, h0.yz), vec3(k1.x, h1.yz)),
              fetch8(vec3(g0.x, e0.y, g0.z), vec3(g1.x, e1.y, g1.z), vec3(h0.x, k0.y, h0.z), vec3(h1.x, k1.y, h1.z)),
              fetch8(vec3(g0.xy, e0.z), vec3(g1.xy, e1.z), vec3(h0.xy, k0.z), vec3(h1.xy, k1.z)));
}
#endif
)";

} // namespace shapetf::internal::commonglsl
