#include "core/rotation.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace quatview {

namespace {

// Inputs are floats; doing the few extra steps in double removes only our own rounding (and keeps
// squared norms of tiny float components from underflowing).
glm::dquat toDouble(const glm::quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); }

// 2·atan2(|v|, |w|): the rotation angle of [w, v] without acos, whose slope blows up near |w| = 1.
double rotationAngle(const glm::dquat& q) {
  return 2.0 * std::atan2(glm::length(glm::dvec3(q.x, q.y, q.z)), std::abs(q.w));
}

}  // namespace

glm::quat pureQuaternion(const glm::vec3& v) { return glm::quat(0.0f, v.x, v.y, v.z); }

glm::quat rotationFromAxisAngle(const glm::vec3& axis, float radians) {
  if (!std::isfinite(radians)) {
    throw std::invalid_argument("rotationFromAxisAngle: angle is not finite");
  }
  const glm::dvec3 a(axis);
  const double len = glm::length(a);  // NaN/Inf components make this non-finite
  if (!std::isfinite(len) || len == 0.0) {
    throw std::invalid_argument("rotationFromAxisAngle: axis is zero or not finite");
  }
  // Half angle: the sandwich q p q^-1 turns by twice the angle in q (docs/CONVENTIONS.md).
  const double half = 0.5 * static_cast<double>(radians);
  const double s = std::sin(half) / len;
  return glm::quat(static_cast<float>(std::cos(half)), static_cast<float>(a.x * s), static_cast<float>(a.y * s),
                   static_cast<float>(a.z * s));
}

glm::vec3 rotateBySandwich(const glm::quat& q, const glm::vec3& p) {
  const glm::quat r = q * pureQuaternion(p) * glm::inverse(q);
  return glm::vec3(r.x, r.y, r.z);
}

AxisAngle toAxisAngle(const glm::quat& q) {
  const glm::dquat d = toDouble(q);
  const glm::dvec3 v(d.x, d.y, d.z);
  const double s = glm::length(v);
  if (!std::isfinite(s) || !std::isfinite(d.w)) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    return {glm::vec3(nan), nan};
  }
  if (s == 0.0) {
    return {glm::vec3(1.0f, 0.0f, 0.0f), 0.0f};  // identity (or zero q): any axis, pick +X
  }
  glm::dvec3 axis = v / s;
  // -q is the same rotation: fold sign(w) into the axis so the angle stays in [0, π].
  bool flip = d.w < 0.0;
  if (d.w == 0.0) {
    // Exactly π: axis and -axis are equal rotations; pick one so q and -q agree.
    const double lead = axis.x != 0.0 ? axis.x : (axis.y != 0.0 ? axis.y : axis.z);
    flip = lead < 0.0;
  }
  if (flip) {
    axis = -axis;
  }
  return {glm::vec3(axis), static_cast<float>(rotationAngle(d))};
}

float angleBetween(const glm::quat& a, const glm::quat& b) {
  // conj(a)·b is a^-1 b up to the positive factor |a|^2, which atan2 ignores.
  const glm::dquat r = glm::conjugate(toDouble(a)) * toDouble(b);
  if (r.w == 0.0 && r.x == 0.0 && r.y == 0.0 && r.z == 0.0) {
    return std::numeric_limits<float>::quiet_NaN();  // a or b is zero: not a rotation
  }
  return static_cast<float>(rotationAngle(r));
}

bool sameRotation(const glm::quat& a, const glm::quat& b, float toleranceRadians) {
  return angleBetween(a, b) <= toleranceRadians;  // NaN compares false
}

std::optional<glm::quat> normalizedRotation(const glm::quat& q) {
  const glm::dquat d = toDouble(q);
  const double len = glm::length(d);
  if (!std::isfinite(len) || len < 1e-12) {
    return std::nullopt;
  }
  const glm::dquat n = d / len;
  return glm::quat(static_cast<float>(n.w), static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z));
}

std::optional<glm::quat> unitRotation(const glm::quat& q) {
  const double len = glm::length(toDouble(q));
  if (std::isfinite(len) && std::abs(len - 1.0) <= 1e-6) return q;
  return normalizedRotation(q);
}

glm::quat quatFromGltf(const std::array<double, 4>& xyzw) {
  // glTF: [x, y, z, w]; GLM's constructor: (w, x, y, z).
  return glm::quat(static_cast<float>(xyzw[3]), static_cast<float>(xyzw[0]), static_cast<float>(xyzw[1]),
                   static_cast<float>(xyzw[2]));
}

glm::quat quatFromGltf(const double xyzw[4]) {
  if (xyzw == nullptr) {
    throw std::invalid_argument("quatFromGltf: null rotation");
  }
  return quatFromGltf(std::array<double, 4>{xyzw[0], xyzw[1], xyzw[2], xyzw[3]});
}

std::string formatWxyz(const glm::quat& q) {
  // %.9g: 9 significant digits always round-trip an IEEE float.
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g,%.9g", static_cast<double>(q.w), static_cast<double>(q.x),
                static_cast<double>(q.y), static_cast<double>(q.z));
  return std::string(buf);
}

}  // namespace quatview
