// Rotation core: the quaternion algebra of docs/QUATERNIONS.md on top of GLM's own glm::quat.
//
// Only what GLM lacks lives here. Use glm::quat products, glm::conjugate, glm::inverse,
// glm::length, glm::normalize, glm::dot, glm::angleAxis and glm::mat3_cast/mat4_cast directly.
// Conventions: glm::quat(w, x, y, z) is scalar first, but GLM *stores* x, y, z, w, so never
// memcpy into it or index it by position. Angles are radians. q and -q are the same rotation,
// so rotations are compared with angleBetween/sameRotation, never component-wise.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatview {

// The pure quaternion [0, v] that carries a point/vector v through products.
glm::quat pureQuaternion(const glm::vec3& v);

// Unit rotation [cos(θ/2), sin(θ/2)·â] turning by `radians` (any finite value, right-handed) about
// `axis` (any finite non-zero length; normalised here); the half-angle form of docs/CONVENTIONS.md. Throws
// std::invalid_argument for a zero or non-finite axis or a non-finite angle.
glm::quat rotationFromAxisAngle(const glm::vec3& axis, float radians);

// q p q^-1 computed literally with quaternion products; q need not be unit (glm::inverse divides
// by |q|^2), but must be non-zero (a zero q gives NaN).
glm::vec3 rotateBySandwich(const glm::quat& q, const glm::vec3& p);

// A rotation as a unit axis and an angle in [0, π] radians; the identity is axis (1,0,0), angle 0.
struct AxisAngle {
  glm::vec3 axis;
  float radians;
};

// Axis-angle of q (any non-zero scale), angle = 2·atan2(|v|, |w|) with sign(w) folded into the axis:
// accurate near 0, never above π, same result for q and -q (exactly π: axis's first non-zero
// component made positive). Zero q -> identity; non-finite q -> NaN axis and angle.
AxisAngle toAxisAngle(const glm::quat& q);

// Angle in [0, π] radians of the rotation taking a to b (a^-1 b), via 2·atan2(|vector|, |scalar|),
// so small angles stay accurate; scale-invariant; 0 for b = -a; NaN if a or b is zero or non-finite.
float angleBetween(const glm::quat& a, const glm::quat& b);

// True when a and b are the same rotation within toleranceRadians (q and -q are the same);
// false if either is zero or non-finite.
bool sameRotation(const glm::quat& a, const glm::quat& b, float toleranceRadians);

// q / |q| (norm taken in double); nullopt when |q| is 0, below 1e-12, or not finite.
std::optional<glm::quat> normalizedRotation(const glm::quat& q);

// Like normalizedRotation, but a q whose norm is already within 1e-6 of 1 comes back bit for bit, so
// an orientation printed with formatWxyz and read back renders exactly as before.
std::optional<glm::quat> unitRotation(const glm::quat& q);

// glTF's x,y,z,w array -> glm::quat(w, x, y, z): the ONE place the order is converted.
// Values are copied as given (not normalised; use normalizedRotation to validate).
glm::quat quatFromGltf(const std::array<double, 4>& xyzw);

// Same as above for a raw x,y,z,w pointer (e.g. tinygltf's node.rotation.data()); must not be null
// (throws std::invalid_argument) and must point at 4 doubles.
glm::quat quatFromGltf(const double xyzw[4]);

// "w,x,y,z" (scalar first, as on the command line), each %.9g so that strtof round-trips the floats.
std::string formatWxyz(const glm::quat& q);

}  // namespace quatview
