#pragma once
/// \file
/// Library entry point: registers every ShapeTF node, engine and dragger with Coin.
///
/// Call once after SoDB::init() (it also calls SoDB::init(), SoNodeKit::init() and
/// SoInteraction::init(), which are idempotent), in any order with other Coin libraries. Calling it
/// again does nothing. Until it has run, .iv files that use ShapeTF nodes do not read.

#include <ShapeTF/ShapeTFExport.h>

namespace ShapeTF {

/// Registers Coin (SoDB, node kits, draggers) and every ShapeTF class; see the file description.
SHAPETF_EXPORT void init();

/// True once init() has run in this process.
SHAPETF_EXPORT bool isInitialized();

} // namespace ShapeTF

/// C entry point for loaders that cannot call C++ (Python through ctypes, then Pivy).
extern "C" SHAPETF_EXPORT void shapetf_init(void);

/// C entry point for ShapeTF::enableHeadlessRendering() (render/HeadlessGL.h): returns 1 when
/// offscreen rendering without a display is available, else 0 with the reason copied into `error`
/// (at most errorSize - 1 characters and a NUL; `error` may be NULL).
extern "C" SHAPETF_EXPORT int shapetf_enable_headless_rendering(char* error, int errorSize);
