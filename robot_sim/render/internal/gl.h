#pragma once

// Private to gazed_render: the one place that includes the EGL and OpenGL headers.
//
// OpenGL entry points: GLVND's libOpenGL exports every core entry point up to GL 4.6 and
// dispatches each call to the vendor library (Mesa) of the context current on the calling
// thread, so the prototypes of <GL/glcorearb.h> link directly and no loader is needed.
// EGL extension functions (eglGetPlatformDisplayEXT) are still looked up with
// eglGetProcAddress, as the EGL spec requires.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <string_view>

namespace gazed::render::internal {

/// Throws std::runtime_error naming `what` and the GL error code if glGetError() reports
/// one (and drains every pending error). Used after set-up steps, never per draw call.
void ThrowIfGlError(std::string_view what);

}  // namespace gazed::render::internal
