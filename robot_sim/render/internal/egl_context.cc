#include "robot_sim/render/internal/egl_context.h"

#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

namespace gazed::render::internal {
namespace {

constexpr const char* kInstallHint =
    " Headless rendering needs Mesa's EGL and its software rasteriser: "
    "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri.";

// eglTerminate ends every context on a display, so the shared display is terminated only
// when the last EglContext goes.
std::mutex display_mutex;
int display_users = 0;

std::string EglErrorHex() {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%04X", static_cast<unsigned>(eglGetError()));
  return text;
}

bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[length] == '\0' || p[length] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

[[noreturn]] void Fail(const std::string& what) {
  throw std::runtime_error("gazed_render: cannot create a headless OpenGL context: " + what);
}

}  // namespace

EglContext::EglContext() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!HasExtension(client_extensions, "EGL_EXT_platform_base") ||
      !HasExtension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    Fail(std::string("EGL lacks EGL_EXT_platform_base or EGL_MESA_platform_surfaceless "
                     "(client extensions: ") +
         (client_extensions ? client_extensions : "none") + ")." + kInstallHint);
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr) Fail("eglGetPlatformDisplayEXT not found.");

  {
    std::lock_guard lock(display_mutex);
    display_ = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                    nullptr);
    EGLint major = 0, minor = 0;
    if (display_ == EGL_NO_DISPLAY || !eglInitialize(display_, &major, &minor)) {
      Fail("eglInitialize on the surfaceless platform failed with " + EglErrorHex() + "." +
           kInstallHint);
    }
    ++display_users;
  }
  // From here on Release() undoes what was done if a later step throws.
  try {
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    if (!HasExtension(extensions, "EGL_KHR_surfaceless_context")) {
      Fail("the EGL display lacks EGL_KHR_surfaceless_context.");
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!HasExtension(extensions, "EGL_KHR_no_config_context")) {
      const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                          EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint count = 0;
      if (!eglChooseConfig(display_, config_attributes, &config, 1, &count) || count < 1) {
        Fail("no EGL config renders with desktop OpenGL (" + EglErrorHex() + ").");
      }
    }
    const EGLint context_attributes[] = {
        EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
        EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    // eglCreateContext makes a context of the thread's bound client API (thread state,
    // restored at once).
    const EGLenum previous_api = eglQueryAPI();
    if (!eglBindAPI(EGL_OPENGL_API)) Fail("eglBindAPI(EGL_OPENGL_API) failed.");
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    eglBindAPI(previous_api);
    if (context_ == EGL_NO_CONTEXT) {
      Fail("eglCreateContext for OpenGL 3.3 core failed with " + EglErrorHex() +
           "; the driver must offer OpenGL 3.3 core or later (Mesa llvmpipe gives 4.5).");
    }
    Current current(*this);
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    if (version == nullptr || renderer == nullptr) {
      Fail("glGetString returned nothing: libOpenGL is not dispatching to the EGL "
           "context (is libGL or OSMesa linked into this program as well?).");
    }
    description_ = std::string("OpenGL ") + version + ", " + renderer;
  } catch (...) {
    Release();
    throw;
  }
}

EglContext::~EglContext() { Release(); }

void EglContext::Release() {
  if (display_ == EGL_NO_DISPLAY) return;
  if (context_ != EGL_NO_CONTEXT) {
    if (eglGetCurrentContext() == context_) {
      eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display_, context_);
    context_ = EGL_NO_CONTEXT;
  }
  std::lock_guard lock(display_mutex);
  if (--display_users == 0) eglTerminate(display_);
  display_ = EGL_NO_DISPLAY;
}

EglContext::Current::Current(EglContext& context) {
  if (eglGetCurrentContext() == context.context_) return;
  display_ = eglGetCurrentDisplay();
  draw_ = eglGetCurrentSurface(EGL_DRAW);
  read_ = eglGetCurrentSurface(EGL_READ);
  context_ = eglGetCurrentContext();
  api_ = eglQueryAPI();  // per thread, like the current context
  ours_ = context.display_;
  eglBindAPI(EGL_OPENGL_API);
  if (!eglMakeCurrent(ours_, EGL_NO_SURFACE, EGL_NO_SURFACE, context.context_)) {
    eglBindAPI(api_);
    throw std::runtime_error(
        "gazed_render: eglMakeCurrent failed with " + EglErrorHex() +
        " (EGL_BAD_ACCESS, 0x3002, means the Renderer is in use on another thread: use "
        "each Renderer from one thread at a time)");
  }
  switched_ = true;
}

EglContext::Current::~Current() {
  if (!switched_) return;
  if (context_ == EGL_NO_CONTEXT) {
    eglMakeCurrent(ours_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  } else {
    eglMakeCurrent(display_, draw_, read_, context_);
  }
  eglBindAPI(api_);
}

}  // namespace gazed::render::internal
