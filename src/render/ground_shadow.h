#pragma once
// The contact shadow under the model (ViewSettings::shadow: `render --shadow`, Ctrl+G in the viewer):
// the model seen from under the ground plane (ground_grid.h, groundShadowCamera) into a small depth
// target, turned into darkness by its height and blurred, then drawn as a black square on the plane.
// It lies in scene space, so it turns with the model. Internal to the renderer (includes the GL loader).
#include <memory>

#include <glad/gl.h>

#include "render/gl_object.h"
#include "render/ground_grid.h"
#include "render/overlays.h"
#include "render/shader_program.h"
#include "render/view_camera.h"

namespace quatview {

class GroundShadow {
 public:
  static constexpr int kSize = 256;  // texels a side of the square (about 85 per bounding-sphere radius)

  // Binds the casting target (its viewport too) and clears its depth; the caller then draws the scene
  // with the shadow camera.
  void beginCasting();
  // Turns the cast depth into the blurred darkness (two passes); leaves one of its targets bound.
  void finishCasting();
  // Into the framebuffer bound now, after the opaque primitives: the depth test keeps it behind the
  // model, no depth is written. Nothing when the camera is under the ground (the ground's back is not
  // darkened). `transparent`: the target's alpha is coverage, so the shadow adds its own.
  void draw(const GroundShadowCamera& shadow, const GroundGridPlane& plane, const ViewCamera& camera, bool transparent);

 private:
  void makeTargets();
  GlTexture depth_, blurred_[2];
  GlFramebuffer casting_, blurring_[2];
  GlVertexArray vertexArray_;  // the passes' and the square's corners come from gl_VertexID
  std::unique_ptr<ShaderProgram> blur_, square_;
  GLint blurStep_ = -1, blurFromDepth_ = -1, blurSource_ = -1;
  GroundSquareUniforms squareUniforms_;
  GLint shadowMatrix_ = -1, opacity_ = -1, shadowTexture_ = -1;
};

}  // namespace quatview
