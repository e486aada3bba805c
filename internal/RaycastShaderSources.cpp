#include <ShapeTF/internal/RaycastShaderSources.h>

namespace shapetf::internal::raycastglsl {

const char* const kVersion = "#version 130\n";

const char* const kQuadVertex = R"(#version 130
out vec2 uv;
void main() {
  uv = gl_Vertex.xy * 0.5 + 0.5;
  gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0);
}
)";

const char* const kImageFragment = R"(#version 130
uniform sampler2D image;
in vec2 uv;
void main() { gl_FragColor = texture(image, uv); }
)";

// Mirrors core/RayCastView.cpp (segment, lattice) and core/RayCaster.cpp (leaping, classification,
// compositing); see those for the reasons. Follows commonglsl::kCommonFragment (jitter hash, LUT
// entries, shading, cubic spline, and the uniforms lut, lutWidth, lighting and volume).
const char* const kRaycastFragment = R"(
uniform mat4 ndcToObject;
uniform vec4 viewport;
uniform vec3 boxMin;
uniform vec3 boxMax;
uniform vec3 spacing;
uniform vec3 dims;
uniform float planeStep;
uniform float voxel;
uniform vec3 axis;
uniform bool jitter;
uniform int mode;
uniform float threshold;
uniform float texelRange;
uniform int lutSize;
uniform float valueScale;
uniform float valueOffset;
uniform bool skip;
uniform sampler3D occupancy;
uniform ivec3 cellCounts;
uniform float cellSize;
uniform int clipCount;
uniform vec4 clip[6];
uniform bool useDepth;
uniform sampler2D sceneDepth;
uniform bool shading;
uniform float gradientThreshold;
uniform vec3 gradientScale;
uniform bool preIntegrated;
uniform sampler2D preTable;
uniform int preSize;
uniform float preMin;
uniform float preScale;
uniform int edgeSteps;
uniform float edgeSpan;

// The pre-integrated mean (E, S) of a slab: bilinear between the grid points, as
// PreIntegratedTable::lookup (texelFetch: no filtering precision loss).
vec4 preMeans(float front, float back) {
  vec2 g = clamp((vec2(front, back) - preMin) * preScale, 0.0, float(preSize - 1));
  ivec2 i = min(ivec2(g), ivec2(preSize - 2));
  vec2 f = g - vec2(i);
  vec4 lo = mix(texelFetch(preTable, i, 0), texelFetch(preTable, i + ivec2(1, 0), 0), f.x);
  vec4 hi = mix(texelFetch(preTable, i + ivec2(0, 1), 0), texelFetch(preTable, i + ivec2(1, 1), 0), f.x);
  return mix(lo, hi, f.y);
}

vec3 unproject(vec3 ndc) {
  vec4 p = ndcToObject * vec4(ndc, 1.0);
  return p.xyz / p.w;
}

vec4 classifyPosition(float position) {
  float x = clamp(position, 0.0, float(lutSize - 1));
  int i = int(x);
  return mix(lutEntry(i), lutEntry(min(i + 1, lutSize - 1)), x - float(i));
}

vec4 classify(float s) { return classifyPosition(valueScale * s + valueOffset); }

#ifdef CUBIC
// The shared spline (internal/ShaderCommonSources.cpp) in texture coordinates of `volume`.
vec3 cubicToVoxels(vec3 t) { return t * vec3(textureSize(volume, 0)); }
vec3 cubicToTexture(vec3 v) { return v / vec3(textureSize(volume, 0)); }
float value(vec3 tc) { return cubicValue(tc) * texelRange; }
// Twice the analytic gradient per voxel: the scale of the linear path's central differences.
vec3 gradientAt(vec3 tc) { return 2.0 * texelRange * cubicDerivative(tc); }
#else
float value(vec3 tc) { return texture(volume, tc).r * texelRange; }
vec3 gradientAt(vec3 tc) {
  vec3 invDims = 1.0 / dims;
  return vec3(value(tc + vec3(invDims.x, 0, 0)) - value(tc - vec3(invDims.x, 0, 0)),
              value(tc + vec3(0, invDims.y, 0)) - value(tc - vec3(0, invDims.y, 0)),
              value(tc + vec3(0, 0, invDims.z)) - value(tc - vec3(0, 0, invDims.z)));
}
#endif

// Shading needs a reliable normal: below gradientThreshold (homogeneous tissue, noise) the colour
// stays unshaded, as core/Compositing.h.
vec3 shadeAt(vec3 rgb, float a, vec3 tc, vec3 dir) {
  vec3 g = gradientAt(tc) * gradientScale;
  float gl = length(g);
  return gl >= gradientThreshold ? shade(rgb, a, abs(dot(g, -dir)) / gl) : rgb;
}

// Edge refinement (core/RayCastView.h): a step split into edgeSteps sub-steps where its two
// table positions differ by more than edgeSpan.
bool refined(int k, float front, float back) { return edgeSteps > 1 && k > 0 && abs(back - front) > edgeSpan; }

// ALPHA: the pre-integrated slab of means m, r reference thicknesses long, shaded at tc, over C;
// true once opaque.
bool compositeSlab(vec4 m, float r, vec3 tc, vec3 dir, inout vec4 C) {
  if (!(m.a > 0.0)) return false;
  float tau = m.a * r;
  float a = 1.0 - exp(-tau);
  float weight = tau > 1e-6 ? a / m.a : r;
  vec3 rgb = min(m.rgb * weight, vec3(a));
  if (shading) rgb = shadeAt(rgb, a, tc, dir);
  float t = 1.0 - C.a;
  C += vec4(rgb * t, a * t);
  return C.a >= threshold;
}

// ALPHA: the post-classified sample c for r reference thicknesses, shaded at tc, over C; true
// once opaque.
bool compositeSample(vec4 c, float r, vec3 tc, vec3 dir, inout vec4 C) {
  if (c.a <= 0.0) return false;
  if (shading) c.rgb = shadeAt(c.rgb, 1.0, tc, dir);
  float a = abs(r - 1.0) <= 1e-6 ? c.a : (c.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - c.a, r));
  float t = (1.0 - C.a) * a;
  C += vec4(c.rgb * t, t);
  return C.a >= threshold;
}

void main() {
  vec2 pix = gl_FragCoord.xy - viewport.xy;
  ivec2 ipix = ivec2(pix);
  vec2 ndc = 2.0 * pix / viewport.zw - 1.0;
  vec3 nearP = unproject(vec3(ndc, -1.0));
  vec3 farP = unproject(vec3(ndc, 1.0));
  vec3 d = farP - nearP;
  float len = length(d);
  if (!(len > 0.0)) discard;
  vec3 dir = d / len;
  float t0 = 0.0, t1 = len;
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0) {
      if (nearP[a] < boxMin[a] || nearP[a] > boxMax[a]) discard;
      continue;
    }
    float inv = 1.0 / dir[a];
    float ta = (boxMin[a] - nearP[a]) * inv, tb = (boxMax[a] - nearP[a]) * inv;
    t0 = max(t0, min(ta, tb));
    t1 = min(t1, max(ta, tb));
  }
  for (int i = 0; i < clipCount; ++i) {
    float s0 = dot(clip[i].xyz, nearP) + clip[i].w;
    float s1 = dot(clip[i].xyz, dir);
    if (s1 == 0.0) {
      if (s0 < 0.0) discard;
    } else if (s1 > 0.0) {
      t0 = max(t0, -s0 / s1);
    } else {
      t1 = min(t1, -s0 / s1);
    }
  }
  if (useDepth) {
    float z = texelFetch(sceneDepth, ipix, 0).r;
    if (z < 1.0) t1 = min(t1, dot(unproject(vec3(ndc, 2.0 * max(z, 0.0) - 1.0)) - nearP, dir));
  }
  if (!(t1 >= t0)) discard;
  // Planes perpendicular to the view axis, as core/RayCastView.cpp.
  float cosine = dot(dir, axis);
  vec3 extent = boxMax - boxMin;
  float axisExtent = dot(abs(axis), extent);
  if (!(cosine > 1e-4)) discard;
  float rayStep = planeStep / cosine;
  float ratio = rayStep / voxel;
  float aipWeight = planeStep / axisExtent;
  float j = jitter ? jitterOffset(ipix) : 0.0;
  float nearest = dot(0.5 * (boxMin + boxMax), axis) - 0.5 * axisExtent;
  float entryPlane = dot(nearP, axis) + t0 * cosine;
  float m = ceil((entryPlane - nearest) / planeStep - 0.5 - j);
  float first = (nearest + (m + 0.5 + j) * planeStep - dot(nearP, axis)) / cosine;
  if (first < t0) first += rayStep;
  if (first > t1) discard;
  int count = int(floor((t1 - first) / rayStep)) + 1;
  vec3 q0 = (nearP + dir * first - boxMin) / spacing;
  vec3 dq = dir * rayStep / spacing;
  vec3 invDims = 1.0 / dims;
  vec4 C = vec4(0.0);
  int nextCheck = 0;
  int lastVisibleK = -2; // the last sample taken in a visible cell
  int previousK = -2;
  float previous = 0.0;
  for (int k = 0; k < count; ++k) {
    vec3 b = clamp(q0 + float(k) * dq, vec3(0.0), dims);
    if (skip && k >= nextCheck) {
      ivec3 c = min(ivec3(b / cellSize), cellCounts - 1);
      int empty = int(texelFetch(occupancy, c, 0).r * 255.0 + 0.5);
#ifdef CUBIC
      // Cubic samples read one voxel beyond the cells' ranges: empty only at distance >= 2.
      empty = empty > 1 ? empty - 1 : 0;
#endif
      vec3 lo = vec3(c - (empty > 0 ? empty - 1 : 0)) * cellSize;
      vec3 hi = vec3(c + (empty > 0 ? empty : 1)) * cellSize;
      float steps = 1e30;
      for (int a = 0; a < 3; ++a) {
        if (dq[a] > 0.0) steps = min(steps, (hi[a] - b[a]) / dq[a]);
        else if (dq[a] < 0.0) steps = min(steps, (lo[a] - b[a]) / dq[a]);
      }
      int jump = int(min(ceil(steps), 1e9));
      if (empty > 0 && lastVisibleK != k - 1) {
        if (jump > 1) k += jump - 1;
        continue;
      }
      // After a sample in a visible cell the next one is taken even in an empty cell: their slab
      // carries the visible sample's value, which the empty cell's range need not hold. (The CPU
      // loop takes it only where the slab's values reach a visible entry.)
      nextCheck = empty > 0 ? k + 1 : k + max(jump, 1);
      if (empty == 0) lastVisibleK = k;
    } else {
      lastVisibleK = k;
    }
    vec3 tc = b * invDims;
    if (mode == 0) {
      float back = valueScale * value(tc) + valueOffset;
      float front = back;
      if (k > 0 && previousK == k - 1) {
        front = previous;
      } else if (k > 0 && (preIntegrated || edgeSteps > 1)) {
        front = valueScale * value(clamp(q0 + float(k - 1) * dq, vec3(0.0), dims) * invDims) + valueOffset;
      }
      previousK = k;
      previous = back;
      vec4 m = preIntegrated ? preMeans(front, back) : vec4(1.0);
      if (refined(k, front, back) && m.a > 0.0) {
        // Edge refinement: edgeSteps sub-steps, each sampled and classified on its own.
        float sub = 1.0 / float(edgeSteps);
        bool opaque = false;
        float f = front;
        for (int i = 1; i <= edgeSteps && !opaque; ++i) {
          vec3 stc = i == edgeSteps ? tc : clamp(q0 + (float(k - 1) + float(i) * sub) * dq, vec3(0.0), dims) * invDims;
          float s = i == edgeSteps ? back : valueScale * value(stc) + valueOffset;
          // A pre-integrated slab is shaded at its middle (core/RayCastView.h).
          vec3 mtc = clamp(q0 + (float(k - 1) + (float(i) - 0.5) * sub) * dq, vec3(0.0), dims) * invDims;
          opaque = preIntegrated ? compositeSlab(preMeans(f, s), ratio * sub, mtc, dir, C)
                                 : compositeSample(classifyPosition(s), ratio * sub, stc, dir, C);
          f = s;
        }
        if (opaque) break;
        continue;
      }
      vec3 middle = k > 0 ? clamp(q0 + (float(k) - 0.5) * dq, vec3(0.0), dims) * invDims : tc;
      if (preIntegrated ? compositeSlab(m, ratio, middle, dir, C) : compositeSample(classifyPosition(back), ratio, tc, dir, C)) break;
      continue;
    }
    vec4 c = classify(value(tc));
    if (mode == 1) {
      C = max(C, vec4(c.rgb * c.a, c.a));
    } else {
      C += vec4(c.rgb * c.a, c.a) * aipWeight;
    }
  }
  gl_FragColor = min(C, vec4(1.0));
}
)";

} // namespace shapetf::internal::raycastglsl
