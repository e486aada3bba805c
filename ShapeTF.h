#pragma once
/// \file
/// Library entry point: registers every ShapeTF node, engine and dragger with Coin.
///
/// Call once after SoDB::init() (it also calls SoDB::init(), SoNodeKit::init() and
/// SoInteraction::init(), which are idempotent), in any order with other Coin libraries. Calling it
/// again does nothing. Until it has run, .iv files that use ShapeTF nodes do not read.

#include <ShapeTF/ShapeTFExport.h>

namespace ShapeTF {

SHAPETF_EXPORT void init();

/// True once init() has run in this process.
SHAPETF_EXPORT bool isInitialized();

} // namespace ShapeTF

/// C entry point for loaders that cannot call C++ (Python through ctypes, then Pivy).
extern "C" SHAPETF_EXPORT void shapetf_init(void);
