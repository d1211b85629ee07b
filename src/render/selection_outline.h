#pragma once
// The outline of the selection over a frame (Renderer::outline): the selected primitives drawn as a
// silhouette into a mask of the frame's size, then every pixel outside the mask within kRadius pixels of
// it painted in kColor over the frame. A frame without a selection never makes or draws any of it.
// Internal to the renderer (includes the GL loader).
#include <memory>

#include <glad/gl.h>

#include "render/gl_object.h"
#include "render/shader_program.h"

namespace quatview {

class SelectionOutline {
 public:
  static constexpr int kRadius = 2;                              // pixels of the frame
  static constexpr float kColor[4] = {1.0f, 0.55f, 0.0f, 1.0f};  // orange, as selections are in 3D tools

  // Binds the mask (width x height, reallocated when the size changes) cleared to 0, and its viewport;
  // the caller then draws the selection with the silhouette shading.
  void beginMask(int width, int height);
  // Paints the outline into `frame` (a framebuffer of the mask's size), no depth test, no depth written.
  void draw(GLuint frame);

 private:
  GlTexture mask_;
  GlFramebuffer maskFramebuffer_;
  GlVertexArray vertexArray_;
  std::unique_ptr<ShaderProgram> program_;
  GLint maskUniform_ = -1, colorUniform_ = -1, radiusUniform_ = -1;
  int width_ = 0, height_ = 0;
};

}  // namespace quatview
