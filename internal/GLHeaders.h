#pragma once
// The one place that includes OpenGL: core and extension entry points of desktop GL (Mesa's
// libOpenGL exports them, so no loader is needed). Only internal/ includes this.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
