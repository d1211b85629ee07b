#include "render/shader_program.h"

#include <vector>

#include "core/error.h"
#include "render/shader_interface.h"

namespace quatview {
namespace {

GLuint compile(GLenum stage, const std::string& text, const std::string& name) {
  const GLuint shader = glCreateShader(stage);
  const char* source = text.c_str();
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == GL_TRUE) return shader;
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1));
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  glDeleteShader(shader);
  throw SystemError("cannot compile shader " + name + (stage == GL_VERTEX_SHADER ? " (vertex): " : " (fragment): ") +
                    log.data());
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertexSource, const std::string& fragmentSource,
                             const std::string& name) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertexSource, name);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragmentSource, name);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);  // the program keeps them alive
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<std::size_t>(length > 1 ? length : 1));
    glGetProgramInfoLog(program_, length, nullptr, log.data());
    glDeleteProgram(program_);
    throw SystemError("cannot link shader program " + name + ": " + log.data());
  }
}

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

std::unique_ptr<ShaderProgram> passProgram(const std::string& vertexSource, const std::string& fragmentSource,
                                           const std::string& name) {
  const std::string prelude = shaderPrelude(VariantKey{});
  return std::make_unique<ShaderProgram>(prelude + vertexSource, prelude + fragmentSource, name);
}

}  // namespace quatview
