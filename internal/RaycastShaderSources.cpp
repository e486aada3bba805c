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

// Mirrors core/RayCastView.cpp (segment, lattice, jitter hash) and core/RayCaster.cpp (leaping,
// classification, shading, compositing); see those for the reasons.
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
uniform sampler3D volume;
uniform float texelRange;
uniform sampler2D lut;
uniform int lutSize;
uniform int lutWidth;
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
uniform vec4 lighting;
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

float jitterOffset(ivec2 p) {
  uint h = uint(p.x) * 1973u + uint(p.y) * 9277u + 26699u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return float(h >> 8) * (1.0 / 16777216.0);
}

vec4 lutEntry(int i) { return texelFetch(lut, ivec2(i % lutWidth, i / lutWidth), 0); }

vec4 classifyPosition(float position) {
  float x = clamp(position, 0.0, float(lutSize - 1));
  int i = int(x);
  return mix(lutEntry(i), lutEntry(min(i + 1, lutSize - 1)), x - float(i));
}

vec4 classify(float s) { return classifyPosition(valueScale * s + valueOffset); }

#ifdef CUBIC
// The cubic B-spline of core/CubicSampling.h from 8 trilinear fetches (the two-fetch form per
// axis: a pair of same-signed weights w_k, w_k+1 is one linear fetch between voxels k and k + 1 at
// fraction w_k+1 / (w_k + w_k+1), weighted by their sum); clamp-to-edge gives its border.
vec3 cubicSize() { return vec3(textureSize(volume, 0)); }
float fetch8(vec3 g0, vec3 g1, vec3 h0, vec3 h1) {
  return g0.z * (g0.y * (g0.x * texture(volume, h0).r + g1.x * texture(volume, vec3(h1.x, h0.y, h0.z)).r) +
                 g1.y * (g0.x * texture(volume, vec3(h0.x, h1.y, h0.z)).r + g1.x * texture(volume, vec3(h1.x, h1.y, h0.z)).r)) +
         g1.z * (g0.y * (g0.x * texture(volume, vec3(h0.x, h0.y, h1.z)).r + g1.x * texture(volume, vec3(h1.x, h0.y, h1.z)).r) +
                 g1.y * (g0.x * texture(volume, vec3(h0.x, h1.y, h1.z)).r + g1.x * texture(volume, h1).r));
}
void cubicTaps(vec3 tc, out vec3 i, out vec3 a) {
  vec3 u = tc * cubicSize() - 0.5;
  i = floor(u);
  a = u - i;
}
void valueTaps(vec3 i, vec3 a, out vec3 g0, out vec3 g1, out vec3 h0, out vec3 h1) {
  vec3 b = 1.0 - a, a2 = a * a, a3 = a2 * a;
  vec3 w0 = b * b * b / 6.0, w1 = (3.0 * a3 - 6.0 * a2 + 4.0) / 6.0, w3 = a3 / 6.0;
  vec3 w2 = 1.0 - w0 - w1 - w3;
  g0 = w0 + w1;
  g1 = w2 + w3;
  vec3 size = cubicSize();
  h0 = (i - 0.5 + w1 / g0) / size;
  h1 = (i + 1.5 + w3 / g1) / size;
}
void derivativeTaps(vec3 i, vec3 a, out vec3 g0, out vec3 g1, out vec3 h0, out vec3 h1) {
  vec3 b = 1.0 - a, a2 = a * a;
  vec3 d1 = 0.5 * (3.0 * a2 - 4.0 * a), d3 = 0.5 * a2;
  g0 = -0.5 * b * b + d1; // d0 + d1 <= -1/2
  g1 = -g0;
  vec3 size = cubicSize();
  h0 = (i - 0.5 + d1 / g0) / size;
  h1 = (i + 1.5 + d3 / g1) / size;
}
float value(vec3 tc) {
  vec3 i, a, g0, g1, h0, h1;
  cubicTaps(tc, i, a);
  valueTaps(i, a, g0, g1, h0, h1);
  return fetch8(g0, g1, h0, h1) * texelRange;
}
// Twice the analytic gradient per voxel: the scale of the linear path's central differences.
vec3 gradientAt(vec3 tc) {
  vec3 i, a, g0, g1, h0, h1, e0, e1, k0, k1;
  cubicTaps(tc, i, a);
  valueTaps(i, a, g0, g1, h0, h1);
  derivativeTaps(i, a, e0, e1, k0, k1);
  return 2.0 * texelRange * vec3(fetch8(vec3(e0.x, g0.yz), vec3(e1.x, g1.yz), vec3(k0.x, h0.yz), vec3(k1.x, h1.yz)),
                                 fetch8(vec3(g0.x, e0.y, g0.z), vec3(g1.x, e1.y, g1.z), vec3(h0.x, k0.y, h0.z), vec3(h1.x, k1.y, h1.z)),
                                 fetch8(vec3(g0.xy, e0.z), vec3(g1.xy, e1.z), vec3(h0.xy, k0.z), vec3(h1.xy, k1.z)));
}
#else
float value(vec3 tc) { return texture(volume, tc).r * texelRange; }
vec3 gradientAt(vec3 tc) {
  vec3 invDims = 1.0 / dims;
  return vec3(value(tc + vec3(invDims.x, 0, 0)) - value(tc - vec3(invDims.x, 0, 0)),
              value(tc + vec3(0, invDims.y, 0)) - value(tc - vec3(0, invDims.y, 0)),
              value(tc + vec3(0, 0, invDims.z)) - value(tc - vec3(0, 0, invDims.z)));
}
#endif

// Edge refinement (core/RayCastView.h): a step split into edgeSteps sub-steps where its two
// table positions differ by more than edgeSpan.
bool refined(int k, float front, float back) { return edgeSteps > 1 && k > 0 && abs(back - front) > edgeSpan; }

// Headlight factors (light, specular, 1) at tc; (1, 0, 0) where the gradient defines no normal.
vec3 shadingFactors(vec3 tc, vec3 dir) {
  vec3 g = gradientAt(tc) * gradientScale;
  float gl = length(g);
  if (!(gl >= gradientThreshold)) return vec3(1.0, 0.0, 0.0);
  float nl = abs(dot(g, -dir)) / gl;
  return vec3(lighting.x + lighting.y * nl, lighting.z * pow(nl, lighting.w), 1.0);
}

// ALPHA: the pre-integrated slab of means m, r reference thicknesses long, shaded at tc, over C;
// true once opaque.
bool compositeSlab(vec4 m, float r, vec3 tc, vec3 dir, inout vec4 C) {
  if (!(m.a > 0.0)) return false;
  float tau = m.a * r;
  float a = 1.0 - exp(-tau);
  float weight = tau > 1e-6 ? a / m.a : r;
  vec3 rgb = min(m.rgb * weight, vec3(a));
  if (shading) {
    vec3 l = shadingFactors(tc, dir);
    if (l.z > 0.0) rgb = min(rgb * l.x + vec3(l.y * a), vec3(a));
  }
  float t = 1.0 - C.a;
  C += vec4(rgb * t, a * t);
  return C.a >= threshold;
}

// ALPHA: the post-classified sample c for r reference thicknesses, shaded at tc, over C; true
// once opaque.
bool compositeSample(vec4 c, float r, vec3 tc, vec3 dir, inout vec4 C) {
  if (c.a <= 0.0) return false;
  if (shading) {
    vec3 l = shadingFactors(tc, dir);
    if (l.z > 0.0) c.rgb = min(c.rgb * l.x + vec3(l.y), vec3(1.0));
  }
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
      if (empty > 0) {
        if (jump > 1) k += jump - 1;
        continue;
      }
      nextCheck = k + max(jump, 1);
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
          opaque = preIntegrated ? compositeSlab(preMeans(f, s), ratio * sub, stc, dir, C)
                                 : compositeSample(classifyPosition(s), ratio * sub, stc, dir, C);
          f = s;
        }
        if (opaque) break;
        continue;
      }
      if (preIntegrated ? compositeSlab(m, ratio, tc, dir, C) : compositeSample(classifyPosition(back), ratio, tc, dir, C)) break;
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
