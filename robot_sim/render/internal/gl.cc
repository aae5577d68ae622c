#include "robot_sim/render/internal/gl.h"

#include <stdexcept>
#include <string>

namespace gazed::render::internal {
namespace {

const char* GlErrorName(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

}  // namespace

void ThrowIfGlError(std::string_view what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // Drain the queue so the next check starts clean (bounded: a lost context repeats).
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  throw std::runtime_error("gazed_render: " + std::string(what) + " failed with " +
                           GlErrorName(first) + " (0x" + std::to_string(first) + ")");
}

}  // namespace gazed::render::internal
