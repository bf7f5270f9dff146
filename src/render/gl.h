// The one place that chooses GL headers. Every GL-vs-GLES difference is a feature macro here;
// code below branches on the feature, never on the platform.
#pragma once

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>  // WebGL2 = OpenGL ES 3.0
// GLSL ES 3.00 needs default precisions; the bodies in shaders/ are shared with GLSL 3.30.
#define SKY_GLSL_PREAMBLE "#version 300 es\nprecision highp float;\nprecision highp int;\n"
#define SKY_GL_HAS_POLYGON_MODE 0  // no glPolygonMode in GLES: wireframe is unavailable
#define SKY_IMGUI_GLSL_VERSION "#version 300 es"
#define SKY_GL_NEEDS_SEAMLESS_CUBEMAP_ENABLE 0  // GLES 3 always filters across cube faces
#define SKY_GL_NEEDS_PROGRAM_POINT_SIZE_ENABLE 0  // GLES 3 always takes gl_PointSize
#else
#include <epoxy/gl.h>  // desktop GL 3.3 core function pointers, loaded on first use
#define SKY_GLSL_PREAMBLE "#version 330 core\n"
#define SKY_GL_HAS_POLYGON_MODE 1
#define SKY_IMGUI_GLSL_VERSION "#version 330 core"
#define SKY_GL_NEEDS_SEAMLESS_CUBEMAP_ENABLE 1  // desktop GL asks for it (GL 3.2+)
#define SKY_GL_NEEDS_PROGRAM_POINT_SIZE_ENABLE 1  // desktop GL uses gl_PointSize only when asked
#endif
