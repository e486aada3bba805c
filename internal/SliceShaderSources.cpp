#include <ShapeTF/internal/SliceShaderSources.h>

namespace shapetf::internal::sliceglsl {


// Object-space vertices. User clip planes (object space, kept where dot >= 0) are applied by
// the GL through gl_ClipDistance; unused entries stay 1 so that an enabled plane the renderer did
// not set never clips.
const char* const kVersion = "#version 130\n";

const char* const kSliceVertex = R"(#version 130
uniform int clipCount;
uniform vec4 clipPlanes[8];
out vec3 objectPosition;
out float gl_ClipDistance[8];
void main() {
  objectPosition = gl_Vertex.xyz;
  for (int i = 0; i < 8; ++i) gl_ClipDistance[i] = i < clipCount ? dot(clipPlanes[i], vec4(gl_Vertex.xyz, 1.0)) : 1.0;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
)";

// Classification (post, in 1D or 2D, or pre-integrated), opacity correction with this fragment's own sample
// distance, shading and compositing output; the sampling differs per path and is prepended
// (sampleValue() on the slice, sampleAt() anywhere in the slab, gradient()). Mirrors core/Classification.h,
// core/PreIntegratedTable.h and core/Compositing.h. Follows commonglsl::kCommonFragment (jitter
// hash, LUT entries, shading, cubic spline, and the uniforms lut, lutWidth, lighting and volume).
const char* const kSliceFragmentCommon = R"(
uniform vec3 tcScale;
uniform vec3 tcOffset;
uniform int lutSize;
uniform float valueScale;
uniform float valueOffset;
uniform int mode;
uniform float aipWeight;
uniform bool preIntegrated;
uniform int subSlabs;
uniform vec3 boxMin;
uniform vec3 boxMax;
uniform sampler2D preTable;
uniform vec2 preGrid;
uniform float preSize;
uniform bool perspective;
uniform vec3 eye;
uniform vec3 viewDirection;
uniform vec3 planeNormal;
uniform float planeSpacing;
uniform float referenceThickness;
uniform bool shading;
uniform vec3 gradientScale;
uniform float gradientThreshold;
uniform bool jitter;
in vec3 objectPosition;

vec3 toTexture(vec3 p) { return p * tcScale + tcOffset; }
float lutPosition(float s) { return valueScale * s + valueOffset; }

vec4 classify(float x) {
  x = max(x, 0.0);
  float f = floor(x);
  int last = lutSize - 1;
  int i0 = int(min(f, float(last)));
  int i1 = min(i0 + 1, last);
  float w = i0 == last ? 0.0 : x - f;
  return mix(lutEntry(i0), lutEntry(i1), w);
}

// 2D classification (value x gradient magnitude), as core/Classification2D.h: entry (v, g) at
// g * lut2DEntries + v of the linear table; rows at gradient bin centres.
uniform bool twoD;
uniform sampler2D lut2D;
uniform int lut2DEntries;
uniform int lut2DRows;
uniform vec2 gradientMap;
vec4 lut2DEntry(int v, int g) {
  int i = g * lut2DEntries + v;
  return texelFetch(lut2D, ivec2(i % lutWidth, i / lutWidth), 0);
}
vec4 classify2D(float x, float y) {
  x = max(x, 0.0);
  float fx = floor(x);
  int lastV = lut2DEntries - 1;
  int v0 = int(min(fx, float(lastV)));
  int v1 = min(v0 + 1, lastV);
  float wx = v0 == lastV ? 0.0 : x - fx;
  y = max(y, 0.0);
  float fy = floor(y);
  int lastG = lut2DRows - 1;
  int g0 = int(min(fy, float(lastG)));
  int g1 = min(g0 + 1, lastG);
  float wy = g0 == lastG ? 0.0 : y - fy;
  return mix(mix(lut2DEntry(v0, g0), lut2DEntry(v1, g0), wx), mix(lut2DEntry(v0, g1), lut2DEntry(v1, g1), wx), wy);
}
vec4 classifyAt(vec3 t) {
  float x = lutPosition(sampleValue(t));
  return twoD ? classify2D(x, gradientMap.x * sampleGradient(t) + gradientMap.y) : classify(x);
}

// The slab's premultiplied colour and opacity from the table's mean emission and extinction.
vec4 slab(float front, float back, float ratio) {
  vec2 g = clamp(vec2(front, back) * preGrid.x + preGrid.y, 0.0, preSize - 1.0);
  vec4 m = texture(preTable, (g + 0.5) / preSize);
  float tau = m.a * ratio;
  float alpha, weight;
  if (tau < 1e-3) {
    weight = ratio * (1.0 - 0.5 * tau); // alpha / S without cancellation
    alpha = m.a * weight;
  } else {
    alpha = 1.0 - exp(-tau);
    weight = alpha / m.a;
  }
  return vec4(min(m.rgb * weight, vec3(alpha)), alpha);
}

void main() {
  vec3 dir = perspective ? normalize(objectPosition - eye) : viewDirection;
  float distance = planeSpacing / max(abs(dot(planeNormal, dir)), 1e-6);
  float ratio = distance / referenceThickness;
  vec3 tc = toTexture(objectPosition);
  vec4 result;
  if (mode == 0) {
    if (preIntegrated) {
#ifdef FAST_SAMPLES
      result = fastSlab(objectPosition, dir, distance, referenceThickness);
#else
      // The slab [-distance / 2, distance / 2] along the ray (shifted by the pixel's jitter in
      // [-1/2, 1/2) slabs), clipped to the volume box, as subSlabs shorter slabs each from its own
      // pair of samples, composited front to back here.
      float shift = jitter ? (jitterOffset(ivec2(gl_FragCoord.xy)) - 0.5) * distance : 0.0;
      vec3 safe = dir + vec3(equal(dir, vec3(0.0))) * 1e-20;
      vec3 a = (boxMin - objectPosition) / safe, b = (boxMax - objectPosition) / safe;
      vec3 lo = min(a, b), hi = max(a, b);
      float s0 = max(max(lo.x, lo.y), max(lo.z, shift - 0.5 * distance));
      float s1 = min(min(hi.x, hi.y), min(hi.z, shift + 0.5 * distance));
      if (s1 <= s0) discard;
      float part = (s1 - s0) / float(subSlabs);
      vec3 p = objectPosition + dir * s0;
      float previous = lutPosition(sampleAt(toTexture(p)));
      result = vec4(0.0);
      for (int i = 1; i <= subSlabs; ++i) {
        p = objectPosition + dir * (s0 + part * float(i));
        float next = lutPosition(sampleAt(toTexture(p)));
        result += (1.0 - result.a) * slab(previous, next, part / referenceThickness);
        previous = next;
      }
#endif
    } else {
      vec4 c = classifyAt(tc);
      float a = c.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - c.a, ratio);
      result = vec4(c.rgb * a, a);
    }
    if (shading && result.a > 0.0) {
      vec3 g = gradient(tc) * gradientScale;
      if (length(g) >= gradientThreshold) {
        result.rgb = shade(result.rgb, result.a, abs(dot(normalize(g), -dir)));
      }
    }
  } else {
    vec4 c = classifyAt(tc);
    result = vec4(c.rgb * c.a, c.a);
    if (mode == 2) result *= aipWeight;
  }
  gl_FragColor = result;
}
)";

const char* const kSample3D = R"(
uniform vec3 voxelStep;
float sampleValue(vec3 t) { return texture(volume, t).r; }
float sampleAt(vec3 t) { return texture(volume, t).r; }
uniform sampler3D gradientVolume;
float sampleGradient(vec3 t) { return texture(gradientVolume, t).r; }
vec3 gradient(vec3 t) {
  return vec3(texture(volume, t + vec3(voxelStep.x, 0, 0)).r - texture(volume, t - vec3(voxelStep.x, 0, 0)).r,
              texture(volume, t + vec3(0, voxelStep.y, 0)).r - texture(volume, t - vec3(0, voxelStep.y, 0)).r,
              texture(volume, t + vec3(0, 0, voxelStep.z)).r - texture(volume, t - vec3(0, 0, voxelStep.z)).r);
}
)";

// The shared cubic B-spline (internal/ShaderCommonSources.cpp, compiled with CUBIC defined) in
// texture coordinates of `volume`, whose voxels are voxelStep apart.
const char* const kSample3DCubic = R"(
uniform vec3 voxelStep;
vec3 cubicToVoxels(vec3 t) { return t / voxelStep; }
vec3 cubicToTexture(vec3 v) { return v * voxelStep; }
float sampleAt(vec3 t) { return cubicValue(t); }
float sampleValue(vec3 t) { return sampleAt(t); }
uniform sampler3D gradientVolume;
float sampleGradient(vec3 t) { return texture(gradientVolume, t).r; }
// Twice per voxel, as the linear path's central differences.
vec3 gradient(vec3 t) { return 2.0 * cubicDerivative(t); }
)";

// Rezk-Salama's intermediate slices: bilinear in two neighbouring voxel layers, blended between
// them (thesis 2.2.2). Post: the renderer binds the two layers around the slice (slice0, slice1).
// Pre-integrated: a run of four layers (slice0..3 = layers layerBase + layerStride * j, clamped
// to the volume) around the slab, and each sample finds its two layers by its own coordinate
// along the stack axis (clipped slab ends differ per fragment). Shading is not offered here.
const char* const kSample2D = R"(
uniform sampler2D slice0;
uniform sampler2D slice1;
uniform sampler2D slice2;
uniform sampler2D slice3;
uniform float sliceWeight;
uniform vec3 planeU;
uniform vec3 planeV;
uniform vec3 stackAxis;
uniform float layerCount;
uniform float layerBase;
uniform float layerStride;
float sampleValue(vec3 t) {
  vec2 uv = vec2(dot(t, planeU), dot(t, planeV));
  return mix(texture(slice0, uv).r, texture(slice1, uv).r, sliceWeight);
}
float sampleAt(vec3 t) {
  vec2 uv = vec2(dot(t, planeU), dot(t, planeV));
  float r = clamp((dot(t, stackAxis) * layerCount - 0.5 - layerBase) / layerStride, 0.0, 3.0);
  int i = int(min(floor(r), 2.0));
  float w = r - float(i);
  if (i == 0) return mix(textureLod(slice0, uv, 0.0).r, textureLod(slice1, uv, 0.0).r, w);
  if (i == 1) return mix(textureLod(slice1, uv, 0.0).r, textureLod(slice2, uv, 0.0).r, w);
  return mix(textureLod(slice2, uv, 0.0).r, textureLod(slice3, uv, 0.0).r, w);
}
vec3 gradient(vec3 t) { return vec3(0.0); }
// 2D classification is not offered on this path (the renderer never sets twoD here).
float sampleGradient(vec3 t) { return 0.0; }
)";

// The 2D path's slabs that stay inside the volume box (the renderer draws those polygons with
// this program; box faces and end slices keep the general one): every fragment's sample j then
// lies at the same coordinate along the stack axis, so the renderer binds its two layers
// (front_j, back_j on units 8 + 2 j, 9 + 2 j) and their weight per slice, and the fragment
// does two fetches per sample, with no clipping and no per-fragment layer choice.
const char* const kFastSlab2D = R"(
uniform sampler2D front0, back0, front1, back1, front2, back2, front3, back3;
uniform vec4 pairWeight;
vec4 slab(float front, float back, float ratio);
vec3 toTexture(vec3 p);
float lutPosition(float s);
float pairSample(sampler2D a, sampler2D b, float w, vec3 p) {
  vec3 t = toTexture(p);
  vec2 uv = vec2(dot(t, planeU), dot(t, planeV));
  return lutPosition(mix(textureLod(a, uv, 0.0).r, textureLod(b, uv, 0.0).r, w));
}
vec4 fastSlab(vec3 origin, vec3 dir, float distance, float reference) {
  float part = distance / float(FAST_SAMPLES - 1);
  float ratio = part / reference;
  vec3 p = origin - 0.5 * distance * dir;
  float v0 = pairSample(front0, back0, pairWeight.x, p);
  float v1 = pairSample(front1, back1, pairWeight.y, p + part * dir);
  vec4 r = slab(v0, v1, ratio);
#if FAST_SAMPLES > 2
  float v2 = pairSample(front2, back2, pairWeight.z, p + 2.0 * part * dir);
  r += (1.0 - r.a) * slab(v1, v2, ratio);
#endif
#if FAST_SAMPLES > 3
  float v3 = pairSample(front3, back3, pairWeight.w, p + 3.0 * part * dir);
  r += (1.0 - r.a) * slab(v2, v3, ratio);
#endif
  return r;
}
)";

const char* const kCompositeVertex = R"(#version 130
void main() { gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0); }
)";

const char* const kCompositeFragment = R"(#version 130
uniform sampler2D accumulated;
// The accumulation buffer has the frame's pixel grid, so pixels are read 1:1.
void main() { gl_FragColor = texelFetch(accumulated, ivec2(gl_FragCoord.xy), 0); }
)";

} // namespace shapetf::internal::sliceglsl
