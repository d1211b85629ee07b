#include "core/framing.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace quatview {

Camera frameSphere(const BoundingSphere& sphere, int width, int height, Projection projection, float zoom,
                   glm::vec2 pan, float fovY) {
  const float aspect = static_cast<float>(width) / static_cast<float>(height);
  const float radius = sphere.radius > 0 ? sphere.radius : 1.0f;
  const float framedRadius = radius * kFramingMargin;

  Camera camera;
  // The tighter of the two fields of view decides: the sphere must fit both ways.
  const float halfFovY = fovY / 2;
  const float halfFovX = std::atan(std::tan(halfFovY) * aspect);
  const float halfFov = std::min(halfFovX, halfFovY);
  // A sphere of radius r exactly fills a cone of half-angle a seen from distance r / sin(a).
  const float fittedDistance = framedRadius / std::sin(halfFov);
  camera.distance = projection == Projection::Perspective ? fittedDistance / zoom : fittedDistance;
  camera.nearPlane = std::max(camera.distance - 2 * radius, 0.01f * radius);
  camera.farPlane = camera.distance + 2 * radius;
  const glm::vec3 target(pan * radius, 0.0f);
  camera.view = glm::lookAt(target + glm::vec3(0, 0, camera.distance), target, glm::vec3(0, 1, 0));

  if (projection == Projection::Perspective) {
    camera.projection = glm::perspective(fovY, aspect, camera.nearPlane, camera.farPlane);
  } else {
    // Half-height = radius (with the same margin) on the smaller side of the image.
    const float halfHeight = (aspect >= 1 ? framedRadius : framedRadius / aspect) / zoom;
    const float halfWidth = halfHeight * aspect;
    camera.projection = glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, camera.nearPlane, camera.farPlane);
  }
  return camera;
}

glm::mat4 orientedModelMatrix(const glm::quat& orientation, const BoundingSphere& sphere) {
  return glm::mat4_cast(orientation) * glm::translate(glm::mat4(1.0f), -sphere.center);
}

}  // namespace quatview
