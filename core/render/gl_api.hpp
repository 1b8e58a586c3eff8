#pragma once
// The one include for OpenGL in core/render: core-profile prototypes from Khronos' glcorearb.h.
// GLVND's libOpenGL exports every core entry point and dispatches to the context made current
// through EGL, so no loader is needed.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
