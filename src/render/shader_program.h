#pragma once
// A linked GLSL program; internal to the renderer (includes the GL loader).
#include <memory>
#include <string>

#include <glad/gl.h>

namespace quatview {

class ShaderProgram {
 public:
  // Compiles and links; throws SystemError with the driver's log on failure.
  ShaderProgram(const std::string& vertexSource, const std::string& fragmentSource, const std::string& name);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

 private:
  GLuint program_ = 0;
};

// A program of the renderer's own passes (the grid, the shadow, the outline): no material, so the
// prelude of the empty VariantKey (shader_interface.h) before each stage.
std::unique_ptr<ShaderProgram> passProgram(const std::string& vertexSource, const std::string& fragmentSource,
                                           const std::string& name);

}  // namespace quatview
