#include "render/selection_outline.h"

#include "render/render_targets.h"
#include "render/shaders.h"

namespace quatview {

void SelectionOutline::beginMask(int width, int height) {
  if (!program_) {
    program_ = passProgram(shaders::kOutlineVert, shaders::kOutlineFrag, "selection outline");
    maskUniform_ = program_->uniform("uMask");
    colorUniform_ = program_->uniform("uColor");
    radiusUniform_ = program_->uniform("uRadius");
    vertexArray_ = GlVertexArray::make();
  }
  if (width != width_ || height != height_) {
    mask_ = GlTexture::make();
    glBindTexture(GL_TEXTURE_2D, mask_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    maskFramebuffer_ = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, maskFramebuffer_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, mask_.get(), 0);
    requireCompleteFramebuffer("selection mask");
    width_ = width;
    height_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, maskFramebuffer_.get());
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
}

void SelectionOutline::draw(GLuint frame) {
  glBindFramebuffer(GL_FRAMEBUFFER, frame);
  glViewport(0, 0, width_, height_);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDepthMask(GL_FALSE);
  glUseProgram(program_->id());
  glUniform1i(maskUniform_, 0);
  glUniform4fv(colorUniform_, 1, kColor);
  glUniform1i(radiusUniform_, kRadius);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, mask_.get());
  glBindVertexArray(vertexArray_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDepthMask(GL_TRUE);
  glEnable(GL_DEPTH_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace quatview
