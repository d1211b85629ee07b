// The studio: three soft boxes (key, fill, rim) and a dim grey room. Directions are environment space
// (+Y up, +Z towards the viewer), so "front" lights shine on the side of the model the camera sees.
#include "ibl/environment_studio.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace quatview {

namespace {

// A rectangular soft box seen from the centre: a plane rectangle at unit distance along `centre`, of
// half-extents tan(halfWidth) x tan(halfHeight), uniform radiance, its edges blended over `softness`
// (in units of the plane) so highlights have no hard rim.
struct SoftBox {
  glm::vec3 centre;
  float halfWidth, halfHeight;  // radians
  float radiance;
  float softness;
};

// Total brightness set so an albedo-0.8 dielectric looks well exposed under PBR Neutral at exposure 0:
// E / pi is about 0.95 facing the key, 0.3-0.4 on the shadow side (docs/IBL.md has the figures).
const std::array<SoftBox, 3> kBoxes{{
    {glm::normalize(glm::vec3(-0.55f, 0.65f, 0.55f)), 0.45f, 0.32f, 5.5f, 0.12f},  // key: large, above-front-left
    {glm::normalize(glm::vec3(0.8f, 0.1f, 0.6f)), 0.30f, 0.38f, 1.6f, 0.15f},      // fill: front-right, low
    {glm::normalize(glm::vec3(0.5f, 0.4f, -0.75f)), 0.14f, 0.45f, 5.0f, 0.06f},    // rim: a tall strip behind-right
}};

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

float boxRadiance(const SoftBox& box, const glm::vec3& d) {
  const float forward = glm::dot(d, box.centre);
  if (forward <= 0.0f) return 0.0f;
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0.0f, 1.0f, 0.0f), box.centre));
  const glm::vec3 up = glm::cross(box.centre, right);
  const float x = std::abs(glm::dot(d, right) / forward), y = std::abs(glm::dot(d, up) / forward);
  const float ex = std::tan(box.halfWidth) - x, ey = std::tan(box.halfHeight) - y;
  return box.radiance * smoothstep(-box.softness, box.softness, ex) * smoothstep(-box.softness, box.softness, ey);
}

// The room: a darker floor, lighter walls meeting it at a soft horizon, the ceiling between the two.
float roomRadiance(const glm::vec3& d) {
  const float floor = 0.05f, walls = 0.12f, ceiling = 0.09f;
  const float aboveHorizon = smoothstep(-0.06f, 0.06f, d.y);
  const float towardsCeiling = smoothstep(0.55f, 0.85f, d.y);
  return floor + aboveHorizon * (walls - floor) + towardsCeiling * (ceiling - walls);
}

float studioRadiance(const glm::vec3& d) {
  float radiance = roomRadiance(d);
  for (const SoftBox& box : kBoxes) radiance = std::max(radiance, boxRadiance(box, d));
  return radiance;
}

}  // namespace

EnvironmentMap studioEnvironmentMap(int width) {
  EnvironmentMap map{width, width / 2, {}};
  map.rgb.resize(static_cast<std::size_t>(map.width) * map.height * 3);
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      float sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const glm::vec2 uv(
            (static_cast<float>(i) + 0.25f + 0.5f * static_cast<float>(k & 1)) / static_cast<float>(map.width),
            (static_cast<float>(j) + 0.25f + 0.5f * static_cast<float>(k >> 1)) / static_cast<float>(map.height));
        sum += studioRadiance(equirectDirection(uv));
      }
      float* p = &map.rgb[(static_cast<std::size_t>(j) * map.width + i) * 3];
      p[0] = p[1] = p[2] = 0.25f * sum;  // neutral white
    }
  }
  return map;
}

PrefilterSettings studioPrefilterSettings() { return {128, 6, 1024}; }

}  // namespace quatview
