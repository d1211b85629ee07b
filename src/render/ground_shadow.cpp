#include "render/ground_shadow.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/overlays.h"
#include "render/render_targets.h"
#include "render/shaders.h"

namespace quatview {
namespace {

GlTexture squareTexture(GLenum internalFormat, GLenum format, GLenum type, GLint filter) {
  GlTexture texture = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(internalFormat), GroundShadow::kSize, GroundShadow::kSize, 0,
               format, type, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  // Past the square's edge nothing is cast: the border is clear (black, depth 1) by clamping to an
  // edge the blur and the margin keep empty.
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

void GroundShadow::makeTargets() {
  blur_ = passProgram(shaders::kShadowBlurVert, shaders::kShadowBlurFrag, "shadow blur");
  blurStep_ = blur_->uniform("uStep");
  blurFromDepth_ = blur_->uniform("uFromDepth");
  blurSource_ = blur_->uniform("uSource");
  square_ = passProgram(shaders::kGroundShadowVert, shaders::kGroundShadowFrag, "ground shadow");
  squareUniforms_ = GroundSquareUniforms::of(*square_);
  shadowMatrix_ = square_->uniform("uShadowMatrix");
  opacity_ = square_->uniform("uOpacity");
  shadowTexture_ = square_->uniform("uShadow");
  vertexArray_ = GlVertexArray::make();

  depth_ = squareTexture(GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, GL_NEAREST);
  casting_ = GlFramebuffer::make();
  glBindFramebuffer(GL_FRAMEBUFFER, casting_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_.get(), 0);
  glDrawBuffer(GL_NONE);  // the measuring program's colours go nowhere: only the depth is cast
  glReadBuffer(GL_NONE);
  requireCompleteFramebuffer("shadow casting");
  for (int i = 0; i < 2; ++i) {
    blurred_[i] = squareTexture(GL_R8, GL_RED, GL_UNSIGNED_BYTE, GL_LINEAR);
    blurring_[i] = GlFramebuffer::make();
    glBindFramebuffer(GL_FRAMEBUFFER, blurring_[i].get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, blurred_[i].get(), 0);
    requireCompleteFramebuffer("shadow blur");
  }
}

void GroundShadow::beginCasting() {
  if (!blur_) makeTargets();
  glBindFramebuffer(GL_FRAMEBUFFER, casting_.get());
  glViewport(0, 0, kSize, kSize);
  glDepthMask(GL_TRUE);
  glClearDepth(1.0);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void GroundShadow::finishCasting() {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(blur_->id());
  glUniform1i(blurSource_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindVertexArray(vertexArray_.get());
  const float texel = 1.0f / static_cast<float>(kSize);
  const GLuint sources[2] = {depth_.get(), blurred_[0].get()};
  for (int i = 0; i < 2; ++i) {  // across, from the depth; then along, from the first pass
    glBindFramebuffer(GL_FRAMEBUFFER, blurring_[i].get());
    glBindTexture(GL_TEXTURE_2D, sources[i]);
    glUniform2f(blurStep_, i == 0 ? texel : 0.0f, i == 0 ? 0.0f : texel);
    glUniform1i(blurFromDepth_, i == 0 ? 1 : 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  glBindVertexArray(0);
  glEnable(GL_DEPTH_TEST);
}

void GroundShadow::draw(const GroundShadowCamera& shadow, const GroundGridPlane& plane, const ViewCamera& camera,
                        bool transparent) {
  // The camera's side of the ground: the eye (perspective) or the view direction (orthographic) in
  // scene space, against the plane's up normal.
  const glm::mat4 toScene = glm::inverse(camera.modelView);
  const glm::vec3 up = glm::cross(plane.axisV, plane.axisU);
  const glm::vec3 eye(toScene[3]);
  const glm::vec3 towardsCamera = camera.orthographic ? glm::vec3(toScene * glm::vec4(0, 0, 1, 0)) : eye - plane.center;
  if (glm::dot(up, towardsCamera) <= 0) return;
  glUseProgram(square_->id());
  squareUniforms_.set(camera, plane, shadow.extent);
  const glm::mat4 shadowMatrix = shadow.projection * shadow.view;
  glUniformMatrix4fv(shadowMatrix_, 1, GL_FALSE, glm::value_ptr(shadowMatrix));
  glUniform1f(opacity_, kShadowOpacity);
  glUniform1i(shadowTexture_, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, blurred_[1].get());
  drawGroundSquare(vertexArray_, transparent);
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace quatview
