#include <ShapeTF/internal/SliceShaders.h>

#include <vector>

namespace shapetf::internal {
namespace {

// Object-space vertices; the texture coordinate is an affine function of the position per brick.
const char* kSliceVertex = R"(#version 130
uniform vec3 tcScale;
uniform vec3 tcOffset;
out vec3 tc;
void main() {
  tc = gl_Vertex.xyz * tcScale + tcOffset;
  gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
)";

// Classification, opacity correction, shading and compositing output; the sampling differs per
// path and is prepended (sampleValue()). Mirrors core/Classification.h and core/Compositing.h.
const char* kSliceFragmentCommon = R"(
uniform sampler2D lut;
uniform int lutSize;
uniform int lutWidth;
uniform float valueScale;
uniform float valueOffset;
uniform int mode;
uniform float alphaRatio;
uniform float aipWeight;
uniform bool shading;
uniform vec3 gradientScale;
uniform vec3 toEye;
uniform vec4 lighting;
uniform float gradientThreshold;
in vec3 tc;

vec4 lutEntry(int i) { return texelFetch(lut, ivec2(i % lutWidth, i / lutWidth), 0); }

vec4 classify(float x) {
  x = max(x, 0.0);
  float f = floor(x);
  int last = lutSize - 1;
  int i0 = int(min(f, float(last)));
  int i1 = min(i0 + 1, last);
  float w = i0 == last ? 0.0 : x - f;
  return mix(lutEntry(i0), lutEntry(i1), w);
}

void main() {
  vec4 c = classify(valueScale * sampleValue(tc) + valueOffset);
  if (mode == 0) {
    if (shading && c.a > 0.0) {
      vec3 g = gradient(tc) * gradientScale;
      if (length(g) >= gradientThreshold) {
        float nl = abs(dot(normalize(g), toEye));
        float light = lighting.x + lighting.y * nl;
        float spec = lighting.z * pow(nl, lighting.w);
        c.rgb = min(c.rgb * light + vec3(spec), vec3(1.0));
      }
    }
    float a = c.a >= 1.0 ? 1.0 : 1.0 - pow(1.0 - c.a, alphaRatio);
    gl_FragColor = vec4(c.rgb * a, a);
  } else if (mode == 1) {
    gl_FragColor = vec4(c.rgb * c.a, c.a);
  } else {
    gl_FragColor = vec4(c.rgb * c.a, c.a) * aipWeight;
  }
}
)";

const char* kSample3D = R"(#version 130
uniform sampler3D volume;
uniform vec3 voxelStep;
float sampleValue(vec3 t) { return texture(volume, t).r; }
vec3 gradient(vec3 t) {
  return vec3(texture(volume, t + vec3(voxelStep.x, 0, 0)).r - texture(volume, t - vec3(voxelStep.x, 0, 0)).r,
              texture(volume, t + vec3(0, voxelStep.y, 0)).r - texture(volume, t - vec3(0, voxelStep.y, 0)).r,
              texture(volume, t + vec3(0, 0, voxelStep.z)).r - texture(volume, t - vec3(0, 0, voxelStep.z)).r);
}
)";

// Rezk-Salama's intermediate slices: bilinear in the two neighbouring slices, blended between
// them (thesis 2.2.2). Shading is not offered on this path (gradient() is never called).
const char* kSample2D = R"(#version 130
uniform sampler2D slice0;
uniform sampler2D slice1;
uniform float sliceWeight;
uniform vec3 planeU;
uniform vec3 planeV;
float sampleValue(vec3 t) {
  vec2 uv = vec2(dot(t, planeU), dot(t, planeV));
  return mix(texture(slice0, uv).r, texture(slice1, uv).r, sliceWeight);
}
vec3 gradient(vec3 t) { return vec3(0.0); }
)";

const char* kCompositeVertex = R"(#version 130
void main() { gl_Position = vec4(gl_Vertex.xy, 0.0, 1.0); }
)";

const char* kCompositeFragment = R"(#version 130
uniform sampler2D accumulated;
// The accumulation buffer has the frame's pixel grid, so pixels are read 1:1.
void main() { gl_FragColor = texelFetch(accumulated, ivec2(gl_FragCoord.xy), 0); }
)";

GLuint compile(GLenum type, const std::vector<const char*>& sources, std::string& error) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, static_cast<GLsizei>(sources.size()), sources.data(), nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    error += std::string("GLSL compile error: ") + log;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

GLuint link(const std::vector<const char*>& vertex, const std::vector<const char*>& fragment, std::string& error) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, error);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, error);
  if (!vs || !fs) {
    if (vs) glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    return 0;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {0};
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    error += std::string("GLSL link error: ") + log;
    glDeleteProgram(program);
    return 0;
  }
  return program;
}

void locate(SliceProgram& p) {
  const GLuint g = p.program;
  p.tcScale = glGetUniformLocation(g, "tcScale");
  p.tcOffset = glGetUniformLocation(g, "tcOffset");
  p.volume = glGetUniformLocation(g, "volume");
  p.slice0 = glGetUniformLocation(g, "slice0");
  p.slice1 = glGetUniformLocation(g, "slice1");
  p.sliceWeight = glGetUniformLocation(g, "sliceWeight");
  p.planeU = glGetUniformLocation(g, "planeU");
  p.planeV = glGetUniformLocation(g, "planeV");
  p.lut = glGetUniformLocation(g, "lut");
  p.lutSize = glGetUniformLocation(g, "lutSize");
  p.lutWidth = glGetUniformLocation(g, "lutWidth");
  p.valueScale = glGetUniformLocation(g, "valueScale");
  p.valueOffset = glGetUniformLocation(g, "valueOffset");
  p.mode = glGetUniformLocation(g, "mode");
  p.alphaRatio = glGetUniformLocation(g, "alphaRatio");
  p.aipWeight = glGetUniformLocation(g, "aipWeight");
  p.shading = glGetUniformLocation(g, "shading");
  p.voxelStep = glGetUniformLocation(g, "voxelStep");
  p.gradientScale = glGetUniformLocation(g, "gradientScale");
  p.toEye = glGetUniformLocation(g, "toEye");
  p.lighting = glGetUniformLocation(g, "lighting");
  p.gradientThreshold = glGetUniformLocation(g, "gradientThreshold");
}

} // namespace

bool SliceShaders::build(std::string& error) {
  if (built()) return true;
  slices3D.program = link({kSliceVertex}, {kSample3D, kSliceFragmentCommon}, error);
  slices2D.program = link({kSliceVertex}, {kSample2D, kSliceFragmentCommon}, error);
  composite = link({kCompositeVertex}, {kCompositeFragment}, error);
  if (!slices3D.program || !slices2D.program || !composite) {
    release();
    return false;
  }
  locate(slices3D);
  locate(slices2D);
  compositeTexture = glGetUniformLocation(composite, "accumulated");
  return true;
}

void SliceShaders::release() {
  for (GLuint* p : {&slices3D.program, &slices2D.program, &composite}) {
    if (*p) glDeleteProgram(*p);
    *p = 0;
  }
}

} // namespace shapetf::internal
