#pragma once

// Private to gazed_render.

#include "robot_sim/render/internal/gl.h"

namespace gazed::render::internal {

/// The renderer's one GLSL 3.30 program: transforms by a clip-from-object matrix, lights
/// with ambient + Lambert from one directional light in the world frame, modulates the
/// albedo by an optional texture, and writes colour to draw buffer 0 and the object id to
/// draw buffer 1 (an unsigned-integer attachment).
///
/// Vertex attributes: location 0 position (object frame), 1 normal (object frame), 2 uv.
class ShaderProgram {
 public:
  /// Uniform locations (-1 if the driver optimised one away).
  struct Uniforms {
    GLint clip_from_object = -1;  ///< mat4: object frame -> clip space.
    GLint rotation_WO = -1;       ///< mat3: object-frame normals -> world frame.
    GLint albedo = -1;            ///< vec3: linear RGB in [0, 1].
    GLint textured = -1;          ///< bool: sample albedo_texture and modulate albedo.
    GLint albedo_texture = -1;    ///< sampler2D on texture unit 0.
    GLint to_light_W = -1;        ///< vec3: unit vector towards the light, world frame.
    GLint ambient = -1;           ///< float.
    GLint diffuse = -1;           ///< float.
    GLint object_id = -1;         ///< uint.
  };

  /// Compiles and links; needs a current GL 3.3+ core context.
  /// @throws std::runtime_error with the driver's compile or link log.
  ShaderProgram();
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  /// glUseProgram(this).
  void Use() const;

  const Uniforms& uniforms() const { return uniforms_; }

 private:
  GLuint program_ = 0;
  Uniforms uniforms_;
};

}  // namespace gazed::render::internal
