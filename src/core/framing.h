#pragma once
// Camera framing shared by every host: the model turns about the centre of its
// bounding sphere, the camera sits on +Z looking at -Z with +Y up, far enough that the sphere fits at
// any orientation, so a rotation never changes the framing.
#include <algorithm>
#include <limits>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatview {

// Axis-aligned box in scene units; empty until a point is added.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};
  bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (b.empty()) return;
    extend(b.min);
    extend(b.max);
  }
};

enum class Projection { Perspective, Orthographic };

// A sphere in scene units.
struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 1.0f;  // > 0
};

// What the camera is fitted to: the box the coordinates mode normalises to, and the sphere the model
// turns about. Fixed for a whole animation, so neither motion nor rotation changes the framing.
struct Framing {
  Bounds bounds;
  BoundingSphere sphere;
};

// The framing of a set of points: their box, and the sphere about the box's centre that holds them all.
// `forEachPoint(visit)` calls visit(const glm::vec3&) for every point, the same points each time (it is
// called twice: for the box, then for the radius about its centre). No point at all: an empty box and
// the unit sphere at the origin; a single point still gets radius 1, so the camera has a distance.
template <typename ForEachPoint>
Framing fitFraming(ForEachPoint&& forEachPoint) {
  Framing framing;
  forEachPoint([&](const glm::vec3& p) { framing.bounds.extend(p); });
  if (framing.bounds.empty()) {
    framing.sphere = {glm::vec3(0.0f), 1.0f};
    return framing;
  }
  const glm::vec3 center = (framing.bounds.min + framing.bounds.max) * 0.5f;
  float radius = 0.0f;
  forEachPoint([&](const glm::vec3& p) { radius = std::max(radius, glm::length(p - center)); });
  framing.sphere = {center, radius > 0.0f ? radius : 1.0f};
  return framing;
}

// View and projection matrices plus the numbers that derive them.
struct Camera {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  float distance = 0;                 // camera to sphere centre, scene units
  float nearPlane = 0, farPlane = 0;  // scene units
};

// Vertical field of view of the perspective camera (radians).
inline constexpr float kPerspectiveFovY = 0.785398163f;  // 45 degrees
// Empty space kept around the sphere: 1.05 means the sphere covers 1/1.05 of the smaller image side.
inline constexpr float kFramingMargin = 1.05f;

// The camera that fits `sphere` in a width x height (pixels, > 0) image at any orientation. `zoom`
// (> 0, 1 = fitted) dollies the perspective camera to distance/zoom or narrows the orthographic view by
// 1/zoom; `pan` moves the camera in its own x/y plane, in bounding-sphere radii.
// `fovY` is the perspective camera's vertical field of view in radians (the fit uses the tighter of it and
// the horizontal one).
Camera frameSphere(const BoundingSphere& sphere, int width, int height, Projection projection, float zoom = 1.0f,
                   glm::vec2 pan = glm::vec2(0.0f), float fovY = kPerspectiveFovY);

// Model matrix: move the sphere centre to the origin, then turn by `orientation` (a unit quaternion).
glm::mat4 orientedModelMatrix(const glm::quat& orientation, const BoundingSphere& sphere);

}  // namespace quatview
