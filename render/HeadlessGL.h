#pragma once
/// \file
/// Offscreen OpenGL with no X display: makes Coin's SoOffscreenRenderer work on a headless machine.
///
/// Debian's Coin 4 builds its offscreen contexts through GLX only, which fails without an X server
/// (and under Xvfb, which refuses Coin's indirect context). enableHeadlessRendering() installs
/// Coin 4's public hook (cc_glglue_context_set_offscreen_cb_functions) with callbacks that create
/// EGL pbuffer contexts on Mesa's surfaceless platform (falling back to EGL's default display):
/// a desktop-OpenGL compatibility-profile context with an 8-bit RGBA, 24-bit depth pbuffer of the
/// requested size. After it, SoOffscreenRenderer (and everything that renders through it, e.g.
/// `shapetf render` and the image tests) works unchanged; on-screen viewers are not affected.
///
/// Call it once before the first SoOffscreenRenderer::render(); calling it again returns the first
/// answer and changes nothing. It returns false, with the reason in `error` when given, when EGL
/// has no usable display, config or context on this machine (Coin's own GLX path then stays in
/// place). Thread safety: call it from the thread that renders.

#include <ShapeTF/ShapeTFExport.h>

#include <string>

namespace ShapeTF {

/// Installs the EGL offscreen contexts (see above); false, with the reason in `error`, when EGL
/// cannot give one.
SHAPETF_EXPORT bool enableHeadlessRendering(std::string* error = nullptr);

} // namespace ShapeTF
