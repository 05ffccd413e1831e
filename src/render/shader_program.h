#pragma once
// A linked GLSL program built from shader files (shader_sources.h). Each stage is compiled from
// the strings "#version 330 core", optional shared files, then the stage's file, each starting
// with "#line 1 N" so that the driver's log names string N; errors become a GlError naming the
// files and quoting the log.
#include <array>
#include <string>
#include <vector>

#include <glad/gl.h>
#include <glm/mat4x4.hpp>

namespace handrig::render {

struct ShaderStage {
  GLenum type;                       ///< GL_VERTEX_SHADER, GL_GEOMETRY_SHADER, GL_FRAGMENT_SHADER
  std::vector<std::string> files;    ///< shared files first, the stage's own file last
};

class ShaderProgram {
 public:
  /// Compiles and links; `name` is for messages ("skin").
  ShaderProgram(const GladGLContext& gl, std::string name, const std::vector<ShaderStage>& stages);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  /// Uniform setters on the program in use; a name the program does not use is ignored (the
  /// driver may optimise uniforms away).
  void set(const char* uniform, float value) const;
  void set(const char* uniform, int value) const;
  void set(const char* uniform, float x, float y) const;
  void set(const char* uniform, const std::array<float, 3>& value) const;
  void set(const char* uniform, const glm::mat4& matrix) const;

 private:
  GLint location(const char* uniform) const;

  const GladGLContext& gl_;
  std::string name_;
  GLuint program_ = 0;
};

}  // namespace handrig::render
