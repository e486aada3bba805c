#include <ShapeTF/render/HeadlessGL.h>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <Inventor/C/glue/gl.h>

#include <cstdio>
#include <mutex>

namespace ShapeTF {
namespace {

// Coin's hook takes plain C function pointers without user data, so the EGL display the
// callbacks share must live at namespace scope; it is written once (under std::call_once) and
// only read afterwards.
struct EglDisplayState {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;
  bool ok = false;
  std::string error;
};

EglDisplayState& displayState() {
  static EglDisplayState state;
  return state;
}

struct OffscreenContext {
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
  // What was current before make_current, restored by reinstate_previous (Coin nests offscreen
  // rendering inside on-screen rendering, e.g. for SoSceneTexture2).
  EGLDisplay previousDisplay = EGL_NO_DISPLAY;
  EGLSurface previousDraw = EGL_NO_SURFACE;
  EGLSurface previousRead = EGL_NO_SURFACE;
  EGLContext previousContext = EGL_NO_CONTEXT;
};

std::string eglErrorText(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

EGLDisplay openDisplay() {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (getPlatformDisplay) {
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) {
      EGLint major = 0, minor = 0;
      if (eglInitialize(d, &major, &minor)) return d;
    }
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d == EGL_NO_DISPLAY) return d;
  EGLint major = 0, minor = 0;
  return eglInitialize(d, &major, &minor) ? d : EGL_NO_DISPLAY;
}

void initializeDisplay(EglDisplayState& s) {
  s.display = openDisplay();
  if (s.display == EGL_NO_DISPLAY) {
    s.error = "no EGL display (neither Mesa's surfaceless platform nor the default display): " +
              eglErrorText("eglInitialize");
    return;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    s.error = eglErrorText("eglBindAPI(EGL_OPENGL_API)");
    return;
  }
  const EGLint attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                               EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                               EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLint count = 0;
  if (!eglChooseConfig(s.display, attributes, &s.config, 1, &count) || count < 1) {
    s.error = "no EGL config with an 8-bit RGBA, 24-bit depth OpenGL pbuffer";
    return;
  }
  // Probe one context now, so that a machine without desktop GL says so here and not as a
  // failed render later.
  const EGLint contextAttributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  EGLContext probe = eglCreateContext(s.display, s.config, EGL_NO_CONTEXT, contextAttributes);
  if (probe == EGL_NO_CONTEXT) {
    s.error = eglErrorText("eglCreateContext (OpenGL compatibility profile)");
    return;
  }
  eglDestroyContext(s.display, probe);
  s.ok = true;
}

cc_glglue_offscreen_data createOffscreen(unsigned int width, unsigned int height) {
  const EglDisplayState& s = displayState();
  if (!s.ok) return nullptr;
  eglBindAPI(EGL_OPENGL_API);
  const EGLint surfaceAttributes[] = {EGL_WIDTH, static_cast<EGLint>(width), EGL_HEIGHT,
                                      static_cast<EGLint>(height), EGL_NONE};
  const EGLint contextAttributes[] = {EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
  auto* c = new OffscreenContext;
  c->surface = eglCreatePbufferSurface(s.display, s.config, surfaceAttributes);
  c->context = eglCreateContext(s.display, s.config, EGL_NO_CONTEXT, contextAttributes);
  if (c->surface == EGL_NO_SURFACE || c->context == EGL_NO_CONTEXT) {
    if (c->surface != EGL_NO_SURFACE) eglDestroySurface(s.display, c->surface);
    if (c->context != EGL_NO_CONTEXT) eglDestroyContext(s.display, c->context);
    delete c;
    return nullptr;
  }
  return c;
}

SbBool makeCurrent(cc_glglue_offscreen_data data) {
  auto* c = static_cast<OffscreenContext*>(data);
  if (!c) return FALSE;
  c->previousDisplay = eglGetCurrentDisplay();
  c->previousDraw = eglGetCurrentSurface(EGL_DRAW);
  c->previousRead = eglGetCurrentSurface(EGL_READ);
  c->previousContext = eglGetCurrentContext();
  return eglMakeCurrent(displayState().display, c->surface, c->surface, c->context) ? TRUE : FALSE;
}

void reinstatePrevious(cc_glglue_offscreen_data data) {
  auto* c = static_cast<OffscreenContext*>(data);
  if (!c) return;
  if (c->previousContext != EGL_NO_CONTEXT && c->previousDisplay != EGL_NO_DISPLAY) {
    eglMakeCurrent(c->previousDisplay, c->previousDraw, c->previousRead, c->previousContext);
  } else {
    eglMakeCurrent(displayState().display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
}

void destruct(cc_glglue_offscreen_data data) {
  auto* c = static_cast<OffscreenContext*>(data);
  if (!c) return;
  const EGLDisplay d = displayState().display;
  if (eglGetCurrentContext() == c->context) eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroySurface(d, c->surface);
  eglDestroyContext(d, c->context);
  delete c;
}

// Coin keeps the pointer it is given, so the table must outlive every render: a constant-initialized
// object of static storage.
cc_glglue_offscreen_cb_functions kCallbacks = {createOffscreen, makeCurrent, reinstatePrevious, destruct};

} // namespace

bool enableHeadlessRendering(std::string* error) {
  static std::once_flag once;
  EglDisplayState& s = displayState();
  std::call_once(once, [&s] {
    initializeDisplay(s);
    if (s.ok) cc_glglue_context_set_offscreen_cb_functions(&kCallbacks);
  });
  if (!s.ok && error) *error = "headless rendering unavailable: " + s.error;
  return s.ok;
}

} // namespace ShapeTF
