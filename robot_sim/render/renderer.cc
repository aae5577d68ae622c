#include "robot_sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "robot_sim/render/internal/egl_context.h"
#include "robot_sim/render/internal/frame_buffer.h"
#include "robot_sim/render/internal/gpu_mesh.h"
#include "robot_sim/render/internal/shader_program.h"

namespace gazed::render {
namespace {

[[noreturn]] void Invalid(const char* function, const std::string& what) {
  throw std::invalid_argument(std::string("gazed::render::Renderer::") + function + ": " +
                              what);
}

// Clip space from the optical frame C, for OpenGL. Window x = u + 0.5 and window y =
// v + 0.5 for the pinhole (u, v) of CameraModel, so pixel (c, r)'s sample point, window
// (c + 0.5, r + 0.5), is exactly pinhole (c, r). Window y grows with v (down the image):
// row 0 of the image is window row 0, the first row glReadPixels returns. Depth maps
// z = near_m .. far_m to -1 .. 1 in normalised device coordinates; clip w = z.
Eigen::Matrix4d ClipFromCamera(const CameraModel& camera) {
  const double w = camera.width, h = camera.height;
  const double n = camera.near_m, f = camera.far_m;
  Eigen::Matrix4d clip = Eigen::Matrix4d::Zero();
  clip(0, 0) = 2 * camera.fx / w;
  clip(0, 2) = 2 * (camera.cx + 0.5) / w - 1;
  clip(1, 1) = 2 * camera.fy / h;
  clip(1, 2) = 2 * (camera.cy + 0.5) / h - 1;
  clip(2, 2) = (f + n) / (f - n);
  clip(2, 3) = -2 * f * n / (f - n);
  clip(3, 2) = 1;
  return clip;
}

}  // namespace

struct Renderer::Impl {
  internal::EglContext context;  // first: made before and destroyed after the GL objects
  std::unique_ptr<internal::ShaderProgram> program;
  std::unique_ptr<internal::FrameBuffer> frame_buffer;
  std::vector<std::unique_ptr<internal::GpuMesh>> meshes;
  cv::Vec3b background_rgb{128, 128, 128};
  int max_image_size = 0;
  int max_texture_size = 0;

  // Deletes the GL objects; call with `context` current (else a GL call could reach
  // whatever other context the thread has current).
  void DeleteGlObjects() {
    meshes.clear();
    frame_buffer.reset();
    program.reset();
  }
};

std::unique_ptr<Renderer> Renderer::Create() {
  auto impl = std::make_unique<Impl>();
  const internal::EglContext::Current current(impl->context);
  try {
    impl->program = std::make_unique<internal::ShaderProgram>();
    impl->frame_buffer = std::make_unique<internal::FrameBuffer>();
    GLint renderbuffer_limit = 0, viewport_limits[2] = {0, 0}, texture_limit = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer_limit);
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport_limits);
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture_limit);
    impl->max_image_size =
        std::min({renderbuffer_limit, viewport_limits[0], viewport_limits[1]});
    impl->max_texture_size = texture_limit;
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    // Counter-clockwise seen from outside in the image is clockwise in window
    // coordinates, whose y axis points down the image (see ClipFromCamera).
    glFrontFace(GL_CW);
    glDisable(GL_DITHER);  // colours exactly as computed
    internal::ThrowIfGlError("setting up the GL state");
  } catch (...) {
    impl->DeleteGlObjects();
    throw;
  }
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Renderer::~Renderer() {
  try {
    const internal::EglContext::Current current(impl_->context);
    impl_->DeleteGlObjects();
  } catch (const std::runtime_error&) {
    // Current on another thread (a caller's bug): drop the objects without GL calls, which
    // would reach this thread's other context if it has one; destroying the context below
    // frees the GL side of them.
    for (auto& mesh : impl_->meshes) static_cast<void>(mesh.release());
    static_cast<void>(impl_->frame_buffer.release());
    static_cast<void>(impl_->program.release());
  }
}

int Renderer::AddMesh(const Mesh& mesh, const Material& material) {
  std::string error;
  if (!mesh.IsValid(&error)) Invalid("AddMesh", "invalid mesh: " + error);
  const cv::Mat& texture = material.texture;
  if (!texture.empty()) {
    if (texture.type() != CV_8UC3) {
      Invalid("AddMesh", "the texture must be CV_8UC3 (RGB), got type " +
                             std::to_string(texture.type()) + " with " +
                             std::to_string(texture.channels()) + " channels");
    }
    if (texture.cols > impl_->max_texture_size || texture.rows > impl_->max_texture_size) {
      Invalid("AddMesh", "the " + std::to_string(texture.cols) + " x " +
                             std::to_string(texture.rows) + " texture exceeds the limit " +
                             std::to_string(impl_->max_texture_size) + "; scale it down");
    }
    if (mesh.uvs.empty()) Invalid("AddMesh", "a textured mesh needs uvs (it has none)");
  }
  const internal::EglContext::Current current(impl_->context);
  impl_->meshes.push_back(std::make_unique<internal::GpuMesh>(mesh, material));
  return static_cast<int>(impl_->meshes.size() - 1);
}

int Renderer::mesh_count() const { return static_cast<int>(impl_->meshes.size()); }

void Renderer::Render(const CameraModel& camera, const Eigen::Isometry3d& X_WorldCamera,
                      const std::vector<Instance>& scene, const Light& light, cv::Mat* rgb,
                      cv::Mat* ids) {
  std::string error;
  if (!camera.IsValid(&error)) Invalid("Render", "invalid camera: " + error);
  if (camera.width > impl_->max_image_size || camera.height > impl_->max_image_size) {
    Invalid("Render", "the " + std::to_string(camera.width) + " x " +
                          std::to_string(camera.height) + " image exceeds the limit " +
                          std::to_string(impl_->max_image_size) + " pixels a side");
  }
  if (rgb == nullptr && ids == nullptr) Invalid("Render", "rgb and ids are both nullptr");
  const double light_norm = light.direction_W.norm();
  if (!(light_norm > 0) || !std::isfinite(light_norm) || !(light.ambient >= 0) ||
      !(light.diffuse >= 0)) {
    std::ostringstream why;
    why << "the light needs a finite non-zero direction_W and ambient, diffuse >= 0; got "
        << "direction_W (" << light.direction_W.transpose() << "), ambient "
        << light.ambient << ", diffuse " << light.diffuse;
    Invalid("Render", why.str());
  }
  for (std::size_t k = 0; k < scene.size(); ++k) {
    if (scene[k].mesh < 0 || scene[k].mesh >= mesh_count()) {
      Invalid("Render", "scene[" + std::to_string(k) + "].mesh = " +
                            std::to_string(scene[k].mesh) + " is not a mesh handle (" +
                            std::to_string(mesh_count()) + " meshes added)");
    }
  }

  const internal::EglContext::Current current(impl_->context);
  internal::FrameBuffer& frame_buffer = *impl_->frame_buffer;
  frame_buffer.Resize(camera.width, camera.height);
  frame_buffer.BindAndClear(impl_->background_rgb);
  impl_->program->Use();
  const auto& uniforms = impl_->program->uniforms();
  const Eigen::Vector3f to_light_W = (-light.direction_W / light_norm).cast<float>();
  glUniform3f(uniforms.to_light_W, to_light_W.x(), to_light_W.y(), to_light_W.z());
  glUniform1f(uniforms.ambient, static_cast<float>(light.ambient));
  glUniform1f(uniforms.diffuse, static_cast<float>(light.diffuse));

  const Eigen::Matrix4d clip_from_world =
      ClipFromCamera(camera) * X_WorldCamera.inverse(Eigen::Isometry).matrix();
  for (const Instance& instance : scene) {
    const Eigen::Matrix4f clip_from_object =
        (clip_from_world * instance.X_WorldObject.matrix()).cast<float>();
    const Eigen::Matrix3f rotation_WO = instance.X_WorldObject.linear().cast<float>();
    glUniformMatrix4fv(uniforms.clip_from_object, 1, GL_FALSE, clip_from_object.data());
    glUniformMatrix3fv(uniforms.rotation_WO, 1, GL_FALSE, rotation_WO.data());
    glUniform1ui(uniforms.object_id, instance.id);
    impl_->meshes[static_cast<std::size_t>(instance.mesh)]->Draw(uniforms);
  }
  if (rgb != nullptr) frame_buffer.ReadColour(rgb);
  if (ids != nullptr) frame_buffer.ReadIds(ids);
  internal::ThrowIfGlError("rendering a frame");
}

const cv::Vec3b& Renderer::background_rgb() const { return impl_->background_rgb; }

void Renderer::set_background_rgb(const cv::Vec3b& rgb) { impl_->background_rgb = rgb; }

int Renderer::max_image_size() const { return impl_->max_image_size; }

int Renderer::max_texture_size() const { return impl_->max_texture_size; }

const std::string& Renderer::gl_description() const {
  return impl_->context.description();
}

}  // namespace gazed::render
