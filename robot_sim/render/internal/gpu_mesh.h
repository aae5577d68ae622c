#pragma once

// Private to gazed_render.

#include "robot_sim/render/internal/gl.h"
#include "robot_sim/render/mesh.h"
#include "robot_sim/render/scene.h"
#include "robot_sim/render/internal/shader_program.h"

namespace gazed::render::internal {

/// A mesh and its material in GL objects: one interleaved vertex buffer (position,
/// normal, uv as 8 floats), an index buffer, a vertex array, and an RGB8 texture with
/// mipmaps when the material has one. Needs the owning context current in every call,
/// the destructor included.
class GpuMesh {
 public:
  /// Uploads `mesh` and `material`.
  /// @pre mesh.IsValid() and the material checked by the caller (Renderer::AddMesh).
  GpuMesh(const Mesh& mesh, const Material& material);
  ~GpuMesh();
  GpuMesh(const GpuMesh&) = delete;
  GpuMesh& operator=(const GpuMesh&) = delete;

  /// Sets the material uniforms, binds the texture to unit 0 and draws the triangles
  /// with the program in use (whose per-instance uniforms the caller has set).
  void Draw(const ShaderProgram::Uniforms& uniforms) const;

 private:
  void Release();  // deletes the GL objects (idempotent: deleting name 0 is ignored)

  GLuint vertex_array_ = 0;
  GLuint vertex_buffer_ = 0;
  GLuint index_buffer_ = 0;
  GLuint texture_ = 0;  // 0: untextured
  GLsizei index_count_ = 0;
  Eigen::Vector3f albedo_;
};

}  // namespace gazed::render::internal
