#include "robot_sim/render/internal/shader_program.h"

#include <stdexcept>
#include <string>

namespace gazed::render::internal {
namespace {

constexpr const char* kVertexShader = R"glsl(#version 330 core
layout(location = 0) in vec3 position_O;
layout(location = 1) in vec3 normal_O;
layout(location = 2) in vec2 uv_in;
uniform mat4 clip_from_object;
uniform mat3 rotation_WO;
out vec3 normal_W;
out vec2 uv;
void main() {
  gl_Position = clip_from_object * vec4(position_O, 1.0);
  normal_W = rotation_WO * normal_O;
  uv = uv_in;
}
)glsl";

constexpr const char* kFragmentShader = R"glsl(#version 330 core
in vec3 normal_W;
in vec2 uv;
uniform vec3 albedo;
uniform bool textured;
uniform sampler2D albedo_texture;
uniform vec3 to_light_W;
uniform float ambient;
uniform float diffuse;
uniform uint object_id;
layout(location = 0) out vec4 colour;
layout(location = 1) out uint id;
void main() {
  vec3 a = albedo;
  if (textured) a *= texture(albedo_texture, uv).rgb;
  float lambert = max(dot(normalize(normal_W), to_light_W), 0.0);
  colour = vec4(clamp(a * (ambient + diffuse * lambert), 0.0, 1.0), 1.0);
  id = object_id;
}
)glsl";

std::string InfoLog(GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  if (is_program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  return log.c_str();
}

GLuint Compile(GLenum stage, const char* source, const char* name) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(shader, false);
    glDeleteShader(shader);
    throw std::runtime_error(std::string("gazed_render: the ") + name +
                             " shader did not compile: " + log);
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram() {
  const GLuint vertex = Compile(GL_VERTEX_SHADER, kVertexShader, "vertex");
  GLuint fragment = 0;
  try {
    fragment = Compile(GL_FRAGMENT_SHADER, kFragmentShader, "fragment");
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);  // flagged; freed with the program
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = InfoLog(program_, true);
    glDeleteProgram(program_);
    throw std::runtime_error("gazed_render: the shader program did not link: " + log);
  }
  auto location = [&](const char* name) { return glGetUniformLocation(program_, name); };
  uniforms_.clip_from_object = location("clip_from_object");
  uniforms_.rotation_WO = location("rotation_WO");
  uniforms_.albedo = location("albedo");
  uniforms_.textured = location("textured");
  uniforms_.albedo_texture = location("albedo_texture");
  uniforms_.to_light_W = location("to_light_W");
  uniforms_.ambient = location("ambient");
  uniforms_.diffuse = location("diffuse");
  uniforms_.object_id = location("object_id");
  Use();
  glUniform1i(uniforms_.albedo_texture, 0);
  ThrowIfGlError("linking the shader program");
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::Use() const { glUseProgram(program_); }

}  // namespace gazed::render::internal
