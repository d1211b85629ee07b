#pragma once
// Where the ground grid lies (`render --grid`, G in the viewer): the plane under the model, across its up
// axis, through the lowest point of the framing box. GL-free, so it is tested without a context.
#include <glm/glm.hpp>

#include "core/framing.h"

namespace quatview {

struct GroundGridPlane {
  glm::vec3 center{0.0f};                    // scene space: the box's centre dropped onto the plane
  glm::vec3 axisU{1, 0, 0}, axisV{0, 0, 1};  // unit, across `up`: the directions of the grid's lines
  float spacing = 1;                         // scene units between lines: 1, 2 or 5 x 10^k
  float extent = 1;                          // half the grid's side, scene units; it fades out towards it
};

// The grid's extent in bounding-sphere radii, and how many lines it has about across the sphere's diameter.
inline constexpr float kGridExtentRadii = 3.0f;
inline constexpr float kGridLinesPerDiameter = 8.0f;

// The largest 1, 2 or 5 x 10^k not above `size` (> 0).
float roundGridSpacing(float size);

// The plane for `framing` (its bounds must not be empty) with the model's up axis `up` in scene space
// (ViewSettings::up: +Y, or what --up names); axisU is the scene axis least along `up`, made
// perpendicular to it, so an axis-aligned up gives lines along the scene's axes.
GroundGridPlane groundGridPlane(const Framing& framing, const glm::vec3& up);

}  // namespace quatview
