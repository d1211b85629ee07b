#pragma once
// What the renderer draws over the model on request (ViewSettings::grid, ::wireframe): the ground grid
// and the wireframe's GL state. Internal to the renderer (includes the GL loader); the lit and debug
// pictures only, never the measuring ones.
#include <memory>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "core/framing.h"
#include "render/gl_object.h"
#include "render/ground_grid.h"
#include "render/shader_program.h"
#include "render/view_camera.h"

namespace quatview {

// The uniforms of a square on the ground plane whose corners come from gl_VertexID (grid.vert,
// ground_shadow.vert): the grid's and the contact shadow's.
struct GroundSquareUniforms {
  GLint modelViewProjection = -1, center = -1, axisU = -1, axisV = -1, extent = -1;

  static GroundSquareUniforms of(const ShaderProgram& program);
  // On the program in use: the camera's model-view-projection, the plane's centre and axes, and
  // `halfSide` (scene units) as the extent.
  void set(const ViewCamera& camera, const GroundGridPlane& plane, float halfSide) const;
};

// Draws the square (a 4-corner strip, `vertexArray` bound) with GroundOverlayState(transparent).
void drawGroundSquare(const GlVertexArray& vertexArray, bool transparent);

// The ground grid (ground_grid.h), its own small program compiled on first use. Drawn after the
// opaque primitives with the depth test and without writing depth, so the model hides it and blended
// primitives still go over it.
class GroundGrid {
 public:
  // Into the framebuffer bound now. `transparent`: the target's alpha is coverage (--background none),
  // so the grid adds its own; else the target stays opaque. Nothing for empty bounds.
  void draw(const Framing& framing, const glm::vec3& up, const ViewCamera& camera, bool transparent);

 private:
  std::unique_ptr<ShaderProgram> program_;
  GlVertexArray vertexArray_;  // the square's corners come from gl_VertexID
  GroundSquareUniforms square_;
  GLint spacing_ = -1, color_ = -1;
};

// While one lives, what lies on the ground plane (the grid, the contact shadow: ground_shadow.h) blends
// over the picture: depth-tested against the model (LEQUAL) without writing depth, both faces, kept at
// the far depth where its square reaches past the sphere's far plane. `transparent`: the target's
// alpha is coverage, so it adds its own; else the target stays opaque. Restores the renderer's state
// after.
class GroundOverlayState {
 public:
  explicit GroundOverlayState(bool transparent);
  ~GroundOverlayState();
  GroundOverlayState(const GroundOverlayState&) = delete;
  GroundOverlayState& operator=(const GroundOverlayState&) = delete;
};

// While one lives, triangles draw as their edges, 1 pixel wide (multisampled as the frame is), in
// black whatever the fragment shader computes (the blend takes neither its colour nor its
// alpha: the target's alpha stays coverage), in front of the surfaces they bound (depth LEQUAL and a
// polygon offset towards the viewer), without writing depth. Restores the renderer's state after.
class WireframeState {
 public:
  WireframeState();
  ~WireframeState();
  WireframeState(const WireframeState&) = delete;
  WireframeState& operator=(const WireframeState&) = delete;
};

// The grid's lines (sRGB) and the opacity of a line near the centre.
inline constexpr glm::vec4 kGridColor{0.62f, 0.64f, 0.68f, 0.85f};

}  // namespace quatview
