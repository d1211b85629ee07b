// The equirectangular and cube-map conventions of environment.h, and bilinear reads of a map.
#include <algorithm>
#include <cmath>

#include "ibl/environment.h"

namespace quatview {

namespace {
constexpr float kPi = 3.14159265358979323846f;
}  // namespace

glm::vec3 equirectDirection(glm::vec2 uv) {
  const float phi = 2.0f * kPi * (uv.x - 0.5f), theta = kPi * uv.y;
  return {-std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)};
}

glm::vec2 equirectCoordinates(const glm::vec3& d) {
  const glm::vec3 n = glm::normalize(d);
  float u = 0.5f + std::atan2(-n.x, n.z) / (2.0f * kPi);
  if (u >= 1.0f) u -= 1.0f;  // atan2 of (-0, -1) is +pi: the seam belongs to u = 0
  return {u, std::acos(std::clamp(n.y, -1.0f, 1.0f)) / kPi};
}

glm::vec3 cubeTexelDirection(int face, float s, float t) {
  const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
  glm::vec3 d;
  switch (face) {
    case 0: d = {1.0f, -tc, -sc}; break;
    case 1: d = {-1.0f, -tc, sc}; break;
    case 2: d = {sc, 1.0f, tc}; break;
    case 3: d = {sc, -1.0f, -tc}; break;
    case 4: d = {sc, -tc, 1.0f}; break;
    default: d = {-sc, -tc, -1.0f}; break;
  }
  return glm::normalize(d);
}

CubeCoordinates cubeCoordinates(const glm::vec3& d) {
  const glm::vec3 a = glm::abs(d);
  // Table 8.19: the major axis picks the face; (sc, tc) / |ma| are the face coordinates.
  float sc = 0.0f, tc = 0.0f, ma = 1.0f;
  int face = 0;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x >= 0.0f ? 0 : 1;
    ma = a.x;
    sc = d.x >= 0.0f ? -d.z : d.z;
    tc = -d.y;
  } else if (a.y >= a.z) {
    face = d.y >= 0.0f ? 2 : 3;
    ma = a.y;
    sc = d.x;
    tc = d.y >= 0.0f ? d.z : -d.z;
  } else {
    face = d.z >= 0.0f ? 4 : 5;
    ma = a.z;
    sc = d.z >= 0.0f ? d.x : -d.x;
    tc = -d.y;
  }
  return {face, 0.5f * (sc / ma + 1.0f), 0.5f * (tc / ma + 1.0f)};
}

glm::vec3 sampleEquirect(const EnvironmentMap& map, glm::vec2 uv) {
  const float x = uv.x * static_cast<float>(map.width) - 0.5f, y = uv.y * static_cast<float>(map.height) - 0.5f;
  const float x0f = std::floor(x), y0f = std::floor(y);
  const float fx = x - x0f, fy = y - y0f;
  const int w = map.width, h = map.height;
  const auto wrap = [w](int i) { return ((i % w) + w) % w; };
  const auto clampRow = [h](int j) { return std::clamp(j, 0, h - 1); };
  const int x0 = wrap(static_cast<int>(x0f)), x1 = wrap(static_cast<int>(x0f) + 1);
  const int y0 = clampRow(static_cast<int>(y0f)), y1 = clampRow(static_cast<int>(y0f) + 1);
  const auto at = [&map](int i, int j) {
    const float* p = &map.rgb[(static_cast<std::size_t>(j) * map.width + i) * 3];
    return glm::vec3(p[0], p[1], p[2]);
  };
  return glm::mix(glm::mix(at(x0, y0), at(x1, y0), fx), glm::mix(at(x0, y1), at(x1, y1), fx), fy);
}

}  // namespace quatview
