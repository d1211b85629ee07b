#include "render/overlays.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/shaders.h"

namespace quatview {
namespace {

// What an overlay's state changes of the renderer's own, back: no blending, depth written, LESS.
void restoreBlendAndDepth() {
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace

void GroundGrid::draw(const Framing& framing, const glm::vec3& up, const ViewCamera& camera, bool transparent) {
  if (framing.bounds.empty()) return;
  if (!program_) {
    program_ = passProgram(shaders::kGridVert, shaders::kGridFrag, "grid");
    square_ = GroundSquareUniforms::of(*program_);
    spacing_ = program_->uniform("uSpacing");
    color_ = program_->uniform("uColor");
    vertexArray_ = GlVertexArray::make();
  }
  const GroundGridPlane plane = groundGridPlane(framing, up);
  glUseProgram(program_->id());
  square_.set(camera, plane, plane.extent);
  glUniform1f(spacing_, plane.spacing);
  glUniform4fv(color_, 1, glm::value_ptr(kGridColor));
  drawGroundSquare(vertexArray_, transparent);  // seen from above or below
}

GroundSquareUniforms GroundSquareUniforms::of(const ShaderProgram& program) {
  GroundSquareUniforms u;
  u.modelViewProjection = program.uniform("uModelViewProjection");
  u.center = program.uniform("uCenter");
  u.axisU = program.uniform("uAxisU");
  u.axisV = program.uniform("uAxisV");
  u.extent = program.uniform("uExtent");
  return u;
}

void GroundSquareUniforms::set(const ViewCamera& camera, const GroundGridPlane& plane, float halfSide) const {
  const glm::mat4 matrix = camera.projection * camera.modelView;
  glUniformMatrix4fv(modelViewProjection, 1, GL_FALSE, glm::value_ptr(matrix));
  glUniform3fv(center, 1, glm::value_ptr(plane.center));
  glUniform3fv(axisU, 1, glm::value_ptr(plane.axisU));
  glUniform3fv(axisV, 1, glm::value_ptr(plane.axisV));
  glUniform1f(extent, halfSide);
}

void drawGroundSquare(const GlVertexArray& vertexArray, bool transparent) {
  const GroundOverlayState state(transparent);
  glBindVertexArray(vertexArray.get());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

GroundOverlayState::GroundOverlayState(bool transparent) {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_CLAMP);
  glEnable(GL_BLEND);
  if (transparent)
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  else
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
}

GroundOverlayState::~GroundOverlayState() {
  glDisable(GL_DEPTH_CLAMP);
  restoreBlendAndDepth();
}

WireframeState::WireframeState() {
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  glEnable(GL_POLYGON_OFFSET_LINE);
  glPolygonOffset(-1.0f, -1.0f);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  // Black lines without a program of their own: colour = source x 0 + target x 0, alpha = the target's.
  glBlendFuncSeparate(GL_ZERO, GL_ZERO, GL_ZERO, GL_ONE);
}

WireframeState::~WireframeState() {
  restoreBlendAndDepth();
  glDisable(GL_POLYGON_OFFSET_LINE);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

}  // namespace quatview
