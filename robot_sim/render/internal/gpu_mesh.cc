#include "robot_sim/render/internal/gpu_mesh.h"

#include <algorithm>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::render::internal {
namespace {

constexpr int kFloatsPerVertex = 8;  // position 3, normal 3, uv 2

void UploadLevel(int level, const cv::Mat& rgb) {
  glPixelStorei(GL_UNPACK_ROW_LENGTH, static_cast<GLint>(rgb.step[0] / rgb.elemSize()));
  glTexImage2D(GL_TEXTURE_2D, level, GL_RGB8, rgb.cols, rgb.rows, 0, GL_RGB,
               GL_UNSIGNED_BYTE, rgb.data);
}

// Mipmaps are box-filtered on the CPU (cv::resize, INTER_AREA) rather than by
// glGenerateMipmap, whose first call costs llvmpipe ~100 ms of shader JIT.
GLuint UploadTexture(const cv::Mat& rgb) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // Row 0 (the image's top) goes to t = 0, so uv v = row / height samples it directly.
  UploadLevel(0, rgb);
  int level = 0;
  for (cv::Mat previous = rgb, next; previous.cols > 1 || previous.rows > 1;
       previous = next) {
    cv::resize(previous, next,
               cv::Size(std::max(1, previous.cols / 2), std::max(1, previous.rows / 2)), 0, 0,
               cv::INTER_AREA);
    UploadLevel(++level, next);
  }
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, level);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  return texture;
}

}  // namespace

GpuMesh::GpuMesh(const Mesh& mesh, const Material& material)
    : index_count_(static_cast<GLsizei>(mesh.indices.size())), albedo_(material.rgb) {
  std::vector<float> vertices;
  vertices.reserve(mesh.positions.size() * kFloatsPerVertex);
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const Eigen::Vector2f uv = mesh.uvs.empty() ? Eigen::Vector2f::Zero() : mesh.uvs[i];
    vertices.insert(vertices.end(),
                    {mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z(),
                     mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z(), uv.x(),
                     uv.y()});
  }
  glGenVertexArrays(1, &vertex_array_);
  glBindVertexArray(vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &index_buffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer_);  // recorded in the vertex array
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  constexpr GLsizei kStride = kFloatsPerVertex * sizeof(float);
  const int offsets[] = {0, 3, 6}, sizes[] = {3, 3, 2};
  for (GLuint attribute = 0; attribute < 3; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, sizes[attribute], GL_FLOAT, GL_FALSE, kStride,
                          reinterpret_cast<const void*>(offsets[attribute] * sizeof(float)));
  }
  glBindVertexArray(0);
  if (!material.texture.empty()) texture_ = UploadTexture(material.texture);
  try {
    ThrowIfGlError("uploading a mesh");
  } catch (...) {
    Release();
    throw;
  }
}

GpuMesh::~GpuMesh() { Release(); }

void GpuMesh::Release() {
  if (texture_ != 0) glDeleteTextures(1, &texture_);
  glDeleteBuffers(1, &index_buffer_);
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
  texture_ = index_buffer_ = vertex_buffer_ = vertex_array_ = 0;
}

void GpuMesh::Draw(const ShaderProgram::Uniforms& uniforms) const {
  glUniform3f(uniforms.albedo, albedo_.x(), albedo_.y(), albedo_.z());
  glUniform1i(uniforms.textured, texture_ != 0 ? 1 : 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindVertexArray(vertex_array_);
  glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace gazed::render::internal
