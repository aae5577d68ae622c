#pragma once

// Private to gazed_render.

#include <string>

#include "robot_sim/render/internal/gl.h"

namespace gazed::render::internal {

/// A headless OpenGL 3.3+ core-profile context on Mesa's surfaceless EGL platform: no
/// display server, no window, no pbuffer; rendering goes to framebuffer objects.
///
/// The EGL display is shared by every EglContext of the process and terminated when the
/// last one is destroyed. A context is current on at most one thread at a time (EGL's
/// rule): work on it inside a Current scope, which binds it to the calling thread and
/// gives the thread back whatever context it had before.
class EglContext {
 public:
  /// Makes `context` current on the calling thread for the scope's lifetime, then restores
  /// the thread's previous context (usually none). Nests; a no-op if already current.
  class Current {
   public:
    /// @throws std::runtime_error if EGL refuses, e.g. the context is current on another
    /// thread.
    explicit Current(EglContext& context);
    ~Current();
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;

   private:
    bool switched_ = false;
    EGLDisplay ours_ = EGL_NO_DISPLAY;
    EGLenum api_ = EGL_NONE;               // the previous binding: client API,
    EGLDisplay display_ = EGL_NO_DISPLAY;  // display, surfaces and context
    EGLSurface draw_ = EGL_NO_SURFACE, read_ = EGL_NO_SURFACE;
    EGLContext context_ = EGL_NO_CONTEXT;
  };

  /// Initialises EGL and creates the context; not current on any thread afterwards.
  /// @throws std::runtime_error saying which step failed and what to install or check.
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& description() const { return description_; }

 private:
  // Destroys the context and drops this user of the display (idempotent).
  void Release();

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string description_;
};

}  // namespace gazed::render::internal
