// Compiling and linking shader programs, with errors that name the files.
#include "render/shader_program.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

#include "render/gl_context.h"
#include "render/shader_sources.h"

namespace handrig::render {
namespace {

const char* stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_FRAGMENT_SHADER: return "fragment";
    default: return "unknown";
  }
}

std::string info_log(const GladGLContext& gl, GLuint object, bool is_program) {
  GLint length = 0;
  if (is_program) gl.GetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else gl.GetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
  if (is_program) gl.GetProgramInfoLog(object, length, nullptr, log.data());
  else gl.GetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

GLuint compile(const GladGLContext& gl, const ShaderStage& stage) {
  std::vector<std::string> strings{"#version 330 core\n"};
  std::string legend = "string 0 = the #version line";
  for (std::size_t i = 0; i < stage.files.size(); ++i) {
    const int n = static_cast<int>(i) + 1;
    strings.push_back("#line 1 " + std::to_string(n) + "\n" + shader_source(stage.files[i]) + "\n");
    legend += ", " + std::to_string(n) + " = " + stage.files[i];
  }
  std::vector<const GLchar*> pointers;
  for (const auto& s : strings) pointers.push_back(s.c_str());

  const GLuint shader = gl.CreateShader(stage.type);
  gl.ShaderSource(shader, static_cast<GLsizei>(pointers.size()), pointers.data(), nullptr);
  gl.CompileShader(shader);
  GLint ok = GL_FALSE;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = info_log(gl, shader, false);
    gl.DeleteShader(shader);
    throw GlError("shader " + stage.files.back() + " (" + stage_name(stage.type) + ") failed to compile (" + legend +
                  "; the log says STRING:LINE):\n" + log);
  }
  return shader;
}

}  // namespace

std::string shader_source(const std::string& name) {
  if (const char* dir = std::getenv("HANDRIG_SHADER_DIR"); dir && *dir) {
    const std::filesystem::path path = std::filesystem::path(dir) / name;
    std::ifstream in(path, std::ios::binary);
    if (!in) throw GlError("shader " + name + " not found in HANDRIG_SHADER_DIR=" + dir + " (" + path.string() + ")");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  if (const auto text = embedded_shader(name)) return std::string(*text);
  throw GlError("shader " + name + " is not embedded in this build (is it in shaders/? re-run cmake)");
}

ShaderProgram::ShaderProgram(const GladGLContext& gl, std::string name, const std::vector<ShaderStage>& stages)
    : gl_(gl), name_(std::move(name)) {
  std::vector<GLuint> shaders;
  try {
    for (const auto& stage : stages) shaders.push_back(compile(gl_, stage));
  } catch (...) {
    for (GLuint s : shaders) gl_.DeleteShader(s);
    throw;
  }
  program_ = gl_.CreateProgram();
  for (GLuint s : shaders) gl_.AttachShader(program_, s);
  gl_.LinkProgram(program_);
  for (GLuint s : shaders) gl_.DeleteShader(s);
  GLint ok = GL_FALSE;
  gl_.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    std::string files;
    for (const auto& stage : stages) files += (files.empty() ? "" : ", ") + stage.files.back();
    const std::string log = info_log(gl_, program_, true);
    gl_.DeleteProgram(program_);
    throw GlError("shader program '" + name_ + "' (" + files + ") failed to link:\n" + log);
  }
}

ShaderProgram::~ShaderProgram() { gl_.DeleteProgram(program_); }

void ShaderProgram::use() const { gl_.UseProgram(program_); }

GLint ShaderProgram::location(const char* uniform) const { return gl_.GetUniformLocation(program_, uniform); }

void ShaderProgram::set(const char* uniform, float value) const { gl_.Uniform1f(location(uniform), value); }
void ShaderProgram::set(const char* uniform, int value) const { gl_.Uniform1i(location(uniform), value); }
void ShaderProgram::set(const char* uniform, float x, float y) const { gl_.Uniform2f(location(uniform), x, y); }
void ShaderProgram::set(const char* uniform, const std::array<float, 3>& v) const {
  gl_.Uniform3f(location(uniform), v[0], v[1], v[2]);
}
void ShaderProgram::set(const char* uniform, const glm::mat4& m) const {
  gl_.UniformMatrix4fv(location(uniform), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace handrig::render
