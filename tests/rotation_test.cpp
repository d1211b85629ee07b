// Rotation core tests: the worked examples of docs/QUATERNIONS.md sections 2-3 with their exact numbers
// (the equation numbers in the test names are listed with what each checks in its section 9), then the
// helpers GLM lacks.
#include "core/rotation.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

namespace quatview {
namespace {

constexpr float kTol = 1e-6f;
const float kSqrt2 = std::sqrt(2.0f);
const float kHalfSqrt2 = std::sqrt(2.0f) / 2.0f;
const float kPi = glm::pi<float>();

const glm::quat kOne(1, 0, 0, 0);
const glm::quat kI(0, 1, 0, 0);
const glm::quat kJ(0, 0, 1, 0);
const glm::quat kK(0, 0, 0, 1);

// Component-wise comparison: right for quaternion *algebra* results (not for rotations, see
// sameRotation). Arguments are (w, x, y, z) like glm::quat's constructor.
void expectQuatNear(const glm::quat& actual, float w, float x, float y, float z, float tol = kTol) {
  EXPECT_NEAR(actual.w, w, tol);
  EXPECT_NEAR(actual.x, x, tol);
  EXPECT_NEAR(actual.y, y, tol);
  EXPECT_NEAR(actual.z, z, tol);
}

void expectQuatNear(const glm::quat& actual, const glm::quat& expected, float tol = kTol) {
  expectQuatNear(actual, expected.w, expected.x, expected.y, expected.z, tol);
}

void expectVecNear(const glm::vec3& actual, const glm::vec3& expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

// Unsigned angle between two vectors, via atan2 so it is accurate at 0 and π.
float vectorAngle(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// Signed angle from a to b about axis n (right-handed), in (-π, π].
float signedAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& n) {
  return std::atan2(glm::dot(glm::normalize(n), glm::cross(a, b)), glm::dot(a, b));
}

// |x - y| for angles, modulo 2π.
float angleDistance(float x, float y) {
  const float d = std::remainder(x - y, 2.0f * kPi);
  return std::abs(d);
}

std::vector<glm::quat> randomQuats(int count, float scaleMin, float scaleMax) {
  std::mt19937 rng(20240613u);  // fixed seed: reproducible failures
  std::uniform_real_distribution<float> component(-1.0f, 1.0f);
  std::uniform_real_distribution<float> scale(scaleMin, scaleMax);
  std::vector<glm::quat> out;
  while (static_cast<int>(out.size()) < count) {
    glm::quat q(component(rng), component(rng), component(rng), component(rng));
    const float len = glm::length(q);
    if (len < 0.1f) continue;  // keep away from 0 so normalising is well conditioned
    out.push_back(q * (scale(rng) / len));
  }
  return out;
}

std::vector<glm::quat> randomUnitQuats(int count) { return randomQuats(count, 1.0f, 1.0f); }

// ---- Hamilton's rules (eq. 1, 3, 4a-4c) with glm's own operator* ----

TEST(HamiltonRules, SquaresAndTripleProductAreMinusOne) {  // eq. 1 / 3
  expectQuatNear(kI * kI, -1, 0, 0, 0, 0.0f);
  expectQuatNear(kJ * kJ, -1, 0, 0, 0, 0.0f);
  expectQuatNear(kK * kK, -1, 0, 0, 0, 0.0f);
  expectQuatNear(kI * kJ * kK, -1, 0, 0, 0, 0.0f);
}

TEST(HamiltonRules, CyclicProducts) {  // eq. 4a-4c
  expectQuatNear(kI * kJ, kK, 0.0f);
  expectQuatNear(kJ * kI, -kK, 0.0f);
  expectQuatNear(kJ * kK, kI, 0.0f);
  expectQuatNear(kK * kJ, -kI, 0.0f);
  expectQuatNear(kK * kI, kJ, 0.0f);
  expectQuatNear(kI * kK, -kJ, 0.0f);
}

TEST(HamiltonRules, ProductIsNotCommutative) {
  const glm::quat ij = kI * kJ;
  const glm::quat ji = kJ * kI;
  EXPECT_NE(ij, ji);
  EXPECT_FLOAT_EQ(glm::dot(ij, ji), -1.0f);  // opposite, not merely different
}

TEST(HamiltonRules, OneIsTheIdentity) {
  for (const glm::quat& q : randomQuats(20, 0.5f, 2.0f)) {
    expectQuatNear(kOne * q, q, 0.0f);
    expectQuatNear(q * kOne, q, 0.0f);
  }
}

// ---- Product formula, conjugate, norm, inverse (eq. 13, 17, 19) ----

TEST(QuaternionAlgebra, Eq13ProductFormulaMatchesGlm) {
  const std::vector<glm::quat> qs = randomQuats(200, 0.5f, 2.0f);
  for (size_t n = 0; n + 1 < qs.size(); n += 2) {
    const glm::quat& qa = qs[n];
    const glm::quat& qb = qs[n + 1];
    // [sa sb - a.b, sa b + sb a + a x b]
    const glm::vec3 a(qa.x, qa.y, qa.z);
    const glm::vec3 b(qb.x, qb.y, qb.z);
    const float s = qa.w * qb.w - glm::dot(a, b);
    const glm::vec3 v = qa.w * b + qb.w * a + glm::cross(a, b);
    expectQuatNear(qa * qb, s, v.x, v.y, v.z, 2e-6f);  // products up to |4|: a few float ulps
  }
}

TEST(QuaternionAlgebra, Eq19ConjugateNegatesTheVectorPart) {
  const glm::quat q(1.5f, -2.0f, 0.25f, 3.0f);
  expectQuatNear(glm::conjugate(q), 1.5f, 2.0f, -0.25f, -3.0f, 0.0f);
  // q q' = |q|^2, a real quaternion (eq. 17 and 19 together).
  const float n2 = 1.5f * 1.5f + 4.0f + 0.0625f + 9.0f;
  expectQuatNear(q * glm::conjugate(q), n2, 0, 0, 0, 1e-5f);
  expectQuatNear(glm::conjugate(q) * q, n2, 0, 0, 0, 1e-5f);
}

TEST(QuaternionAlgebra, Eq17Norm) {
  EXPECT_FLOAT_EQ(glm::length(glm::quat(1, 2, 2, 4)), 5.0f);  // sqrt(1 + 4 + 4 + 16)
  EXPECT_FLOAT_EQ(glm::length(glm::quat(kHalfSqrt2, 0, 0, kHalfSqrt2)), 1.0f);
  for (const glm::quat& q : randomQuats(50, 0.5f, 2.0f)) {
    const glm::vec3 v(q.x, q.y, q.z);
    EXPECT_NEAR(glm::length(q), std::sqrt(q.w * q.w + glm::dot(v, v)), kTol);
  }
}

TEST(QuaternionAlgebra, InverseTimesQIsOne) {
  for (const glm::quat& q : randomQuats(50, 0.5f, 3.0f)) {
    expectQuatNear(q * glm::inverse(q), 1, 0, 0, 0);
    expectQuatNear(glm::inverse(q) * q, 1, 0, 0, 0);
  }
}

// ---- The worked examples (eq. 22-36) ----

TEST(SeedExamples, Eq22PureQuaternion) { expectQuatNear(pureQuaternion(glm::vec3(2, -3, 0.5f)), 0, 2, -3, 0.5f, 0.0f); }

TEST(SeedExamples, Eq27To29PerpendicularCase) {
  const glm::quat q(kHalfSqrt2, 0, 0, kHalfSqrt2);         // [√2/2, √2/2 k]
  const glm::quat p = pureQuaternion(glm::vec3(2, 0, 0));  // [0, 2i]
  const glm::quat qp = q * p;
  expectQuatNear(qp, 0, kSqrt2, kSqrt2, 0);  // [0, √2 i + √2 j]
  // Pure, norm kept, turned 45° about k: the special case works with q p alone.
  const glm::vec3 r(qp.x, qp.y, qp.z);
  EXPECT_NEAR(glm::length(r), 2.0f, kTol);
  EXPECT_NEAR(signedAngle(glm::vec3(2, 0, 0), r, glm::vec3(0, 0, 1)), kPi / 4, kTol);
}

// The oblique example of docs/QUATERNIONS.md section 3: v = (√2/2)(i + k), q = [cos 45°, sin 45° v], p = [0, 2i].
glm::quat seedQ() {
  const float theta = kPi / 4;
  const glm::vec3 v(kHalfSqrt2, 0, kHalfSqrt2);
  const glm::vec3 sv = std::sin(theta) * v;
  return glm::quat(std::cos(theta), sv.x, sv.y, sv.z);
}

TEST(SeedExamples, Eq30To32NonPerpendicularQpIsNotPure) {
  const glm::quat q = seedQ();
  expectQuatNear(q, kHalfSqrt2, 0.5f, 0, 0.5f);
  const glm::quat qp = q * pureQuaternion(glm::vec3(2, 0, 0));
  expectQuatNear(qp, -1, kSqrt2, 1, 0);  // [-1, √2 i + j]
  // Not pure, and the vector part shrank from 2 to √3.
  EXPECT_NEAR(glm::length(glm::vec3(qp.x, qp.y, qp.z)), std::sqrt(3.0f), kTol);
}

TEST(SeedExamples, Eq33To34Inverse) {
  const glm::quat q = seedQ();
  const glm::quat inv = glm::inverse(q);
  expectQuatNear(inv, 0.5f * kSqrt2, -0.5f, 0, -0.5f);  // ½[√2, -i - k]
  expectQuatNear(glm::conjugate(q), inv);               // unit q: inverse = conjugate (eq. 33)
}

TEST(SeedExamples, Eq35To36SandwichIsPureKeepsNormAndDoublesTheAngle) {
  const glm::quat q = seedQ();
  const glm::vec3 p(2, 0, 0);
  const glm::quat qp = q * pureQuaternion(p);
  const glm::quat qpq = qp * glm::inverse(q);
  expectQuatNear(qpq, 0, 1, kSqrt2, 1);  // [0, i + √2 j + k]
  expectVecNear(rotateBySandwich(q, p), glm::vec3(1, kSqrt2, 1));

  const glm::vec3 r(qpq.x, qpq.y, qpq.z);
  EXPECT_NEAR(glm::length(r), 2.0f, kTol);  // eq. 36: norm kept

  // The rotation is 90° about v, twice the 45° put into q ...
  const glm::vec3 v(kHalfSqrt2, 0, kHalfSqrt2);
  const AxisAngle aa = toAxisAngle(q);
  EXPECT_NEAR(aa.radians, kPi / 2, kTol);
  expectVecNear(aa.axis, v);
  // ... seen where it is measured: between the parts of p and p' perpendicular to v
  // (p = i - k + (i + k), p' = √2 j + (i + k)).
  const glm::vec3 pPerp = p - glm::dot(p, v) * v;
  const glm::vec3 rPerp = r - glm::dot(r, v) * v;
  expectVecNear(pPerp, glm::vec3(1, 0, -1));
  expectVecNear(rPerp, glm::vec3(0, kSqrt2, 0));
  EXPECT_NEAR(signedAngle(pPerp, rPerp, v), kPi / 2, kTol);
  // p itself is not perpendicular to v, so p and p' are only 60° apart: cos = (2·1)/(2·2).
  EXPECT_NEAR(vectorAngle(p, r), kPi / 3, kTol);
}

// ---- eq. 37: rotationFromAxisAngle ----

TEST(RotationFromAxisAngle, Eq37SeedAxisNinetyDegrees) {
  const glm::vec3 v(kHalfSqrt2, 0, kHalfSqrt2);
  const float c = std::cos(kPi / 4);
  const float s = std::sin(kPi / 4);
  expectQuatNear(rotationFromAxisAngle(v, kPi / 2), c, s * v.x, s * v.y, s * v.z);
  // The axis need not be unit: (i + k) gives the same quaternion.
  expectQuatNear(rotationFromAxisAngle(glm::vec3(1, 0, 1), kPi / 2), c, s * v.x, 0, s * v.z);
  // And it is exactly seedQ() (its 45° is the half angle of 90°).
  expectQuatNear(rotationFromAxisAngle(v, kPi / 2), seedQ());
}

TEST(RotationFromAxisAngle, TurnsAPerpendicularVectorByExactlyTheAngle) {
  const glm::vec3 axis(1, 2, 3);                                     // deliberately not unit
  const glm::vec3 p = glm::cross(axis, glm::vec3(0.5f, -1, 0.25f));  // perpendicular to axis
  const std::vector<float> angles = {0.0f, 1e-4f, 0.01f, kPi / 2, kPi * 179 / 180, kPi, kPi * 3 / 2, -kPi / 3};
  for (float theta : angles) {
    SCOPED_TRACE(theta);
    const glm::quat q = rotationFromAxisAngle(axis, theta);
    EXPECT_NEAR(glm::length(q), 1.0f, kTol);
    const glm::vec3 r = rotateBySandwich(q, p);
    EXPECT_NEAR(glm::length(r), glm::length(p), 1e-5f * glm::length(p));
    EXPECT_NEAR(glm::dot(glm::normalize(r), glm::normalize(axis)), 0.0f, kTol);  // stays perpendicular
    EXPECT_LE(angleDistance(signedAngle(p, r, axis), theta), 2e-6f);             // 270° shows up as -90°
  }
}

TEST(RotationFromAxisAngle, TinyAngleIsResolved) {
  const glm::vec3 p(0, 1, 0);
  const glm::vec3 r = rotateBySandwich(rotationFromAxisAngle(glm::vec3(1, 0, 0), 1e-4f), p);
  EXPECT_NEAR(r.z, std::sin(1e-4f), 1e-9f);  // sin(1e-4) ≈ 1e-4: the turn is not lost in rounding
}

TEST(RotationFromAxisAngle, AgreesWithGlmAngleAxis) {
  const std::vector<glm::vec3> axes = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 2, 3}, {-0.3f, 0.1f, 5}};
  for (const glm::vec3& axis : axes) {
    for (float theta : {0.0f, 0.3f, kPi / 2, 2.5f, kPi, 4.0f, -1.0f}) {
      expectQuatNear(rotationFromAxisAngle(axis, theta), glm::angleAxis(theta, glm::normalize(axis)));
    }
  }
}

TEST(RotationFromAxisAngle, FullTurnIsMinusOneAndStillTheIdentityRotation) {
  const glm::quat q = rotationFromAxisAngle(glm::vec3(0, 1, 0), 2 * kPi);
  expectQuatNear(q, -1, 0, 0, 0);
  EXPECT_TRUE(sameRotation(q, kOne, kTol));
  expectVecNear(rotateBySandwich(q, glm::vec3(1, 2, 3)), glm::vec3(1, 2, 3), 2e-6f);
}

TEST(RotationFromAxisAngle, RejectsZeroAndNonFiniteAxisOrAngle) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(rotationFromAxisAngle(glm::vec3(0, 0, 0), 1.0f), std::invalid_argument);
  EXPECT_THROW(rotationFromAxisAngle(glm::vec3(nan, 0, 1), 1.0f), std::invalid_argument);
  EXPECT_THROW(rotationFromAxisAngle(glm::vec3(0, inf, 0), 1.0f), std::invalid_argument);
  EXPECT_THROW(rotationFromAxisAngle(glm::vec3(0, 0, 1), nan), std::invalid_argument);
  EXPECT_THROW(rotationFromAxisAngle(glm::vec3(0, 0, 1), inf), std::invalid_argument);
  try {
    rotationFromAxisAngle(glm::vec3(0, 0, 0), 1.0f);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "rotationFromAxisAngle: axis is zero or not finite");
  }
}

TEST(RotationFromAxisAngle, TinyButNonZeroAxisIsAccepted) {
  // |axis|^2 underflows in float; the norm is taken in double so the direction survives.
  const glm::quat q = rotationFromAxisAngle(glm::vec3(0, 0, 1e-30f), kPi / 2);
  expectQuatNear(q, kHalfSqrt2, 0, 0, kHalfSqrt2);
}

// ---- rotateBySandwich vs GLM's q*v and the matrix casts ----

TEST(RotateBySandwich, AgreesWithGlmQuatTimesVecAndMatrixCasts) {
  const std::vector<glm::quat> qs = randomUnitQuats(100);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<float> coord(-3.0f, 3.0f);
  for (const glm::quat& q : qs) {
    const glm::vec3 p(coord(rng), coord(rng), coord(rng));
    const glm::vec3 r = rotateBySandwich(q, p);
    expectVecNear(r, q * p, 1e-5f);  // |p| up to ~5: a few float ulps
    expectVecNear(r, glm::mat3_cast(q) * p, 1e-5f);
    expectVecNear(r, glm::vec3(glm::mat4_cast(q) * glm::vec4(p, 1.0f)), 1e-5f);
    EXPECT_FLOAT_EQ(glm::mat4_cast(q)[3][3], 1.0f);
  }
}

TEST(RotateBySandwich, ScaleOfQDoesNotMatter) {
  // glm's q*v assumes |q| = 1; the literal sandwich divides by |q|^2 through glm::inverse.
  const glm::quat unit = rotationFromAxisAngle(glm::vec3(1, 1, 0), 1.0f);
  const glm::vec3 p(0.5f, -2, 1);
  expectVecNear(rotateBySandwich(3.0f * unit, p), rotateBySandwich(unit, p), 2e-6f);
  expectVecNear(rotateBySandwich(-0.25f * unit, p), rotateBySandwich(unit, p), 2e-6f);
}

TEST(RotateBySandwich, QAndMinusQRotateTheSame) {
  for (const glm::quat& q : randomUnitQuats(30)) {
    expectVecNear(rotateBySandwich(-q, glm::vec3(1, 2, 3)), rotateBySandwich(q, glm::vec3(1, 2, 3)), 2e-6f);
  }
}

// ---- toAxisAngle ----

TEST(ToAxisAngle, IdentityIsAxisXAngleZero) {
  const AxisAngle aa = toAxisAngle(kOne);
  EXPECT_EQ(aa.axis, glm::vec3(1, 0, 0));
  EXPECT_EQ(aa.radians, 0.0f);
  const AxisAngle neg = toAxisAngle(-kOne);  // -1 is also the identity rotation
  EXPECT_EQ(neg.axis, glm::vec3(1, 0, 0));
  EXPECT_EQ(neg.radians, 0.0f);
}

TEST(ToAxisAngle, RoundTripsAcrossTheRange) {
  const glm::vec3 axis = glm::normalize(glm::vec3(-1, 2, 0.5f));
  for (float theta : {1e-6f, 1e-3f, 0.5f, kPi / 2, 2.0f, 3.0f, kPi - 1e-3f}) {
    SCOPED_TRACE(theta);
    const AxisAngle aa = toAxisAngle(rotationFromAxisAngle(axis, theta));
    EXPECT_NEAR(aa.radians, theta, kTol * std::max(1.0f, theta) * 0.5f);
    expectVecNear(aa.axis, axis);
    EXPECT_NEAR(glm::length(aa.axis), 1.0f, kTol);
  }
}

TEST(ToAxisAngle, TinyAngleStaysAccurateWhereAcosAndGlmAxisFail) {
  const float theta = 1e-6f;
  const glm::quat q = rotationFromAxisAngle(glm::vec3(1, 0, 0), theta);
  EXPECT_EQ(q.w, 1.0f);  // cos(5e-7) rounds to exactly 1 in float
  const AxisAngle aa = toAxisAngle(q);
  EXPECT_NEAR(aa.radians, theta, 1e-12f);  // relative error ~1e-7
  EXPECT_EQ(aa.axis, glm::vec3(1, 0, 0));
  // The acos form 2·acos(w) sees w = 1 and loses the whole rotation.
  EXPECT_EQ(2.0f * std::acos(q.w), 0.0f);
  // GLM 0.9.9.8's glm::axis computes 1 - w^2 = 0 and falls back to +Z: the wrong axis.
  const glm::vec3 glmAxis = glm::axis(q);
  EXPECT_NEAR(glm::dot(glmAxis, glm::vec3(1, 0, 0)), 0.0f, kTol);
}

TEST(ToAxisAngle, NeverAbovePiAndFoldsTheSignOfW) {
  // 300° about +Y is 60° about -Y; GLM 0.9.9.8's glm::angle returns 300° here (acos branch)
  // but 40° for 320° (asin branch): discontinuous and sometimes > π.
  const glm::quat q = rotationFromAxisAngle(glm::vec3(0, 1, 0), glm::radians(300.0f));
  EXPECT_GT(glm::angle(q), kPi);
  const AxisAngle aa = toAxisAngle(q);
  EXPECT_NEAR(aa.radians, glm::radians(60.0f), kTol);
  expectVecNear(aa.axis, glm::vec3(0, -1, 0));
  // Just below a full turn: a tiny turn the other way.
  const AxisAngle nearFull = toAxisAngle(rotationFromAxisAngle(glm::vec3(0, 0, 1), 2 * kPi - 1e-3f));
  EXPECT_NEAR(nearFull.radians, 1e-3f, 1e-6f);
  expectVecNear(nearFull.axis, glm::vec3(0, 0, -1));
  for (const glm::quat& r : randomQuats(200, 0.5f, 2.0f)) {
    const AxisAngle x = toAxisAngle(r);
    EXPECT_GE(x.radians, 0.0f);
    EXPECT_LE(x.radians, kPi);
  }
}

TEST(ToAxisAngle, NearPiRoundTripsAsTheSameRotation) {
  const glm::vec3 axis = glm::normalize(glm::vec3(3, -1, 2));
  for (float theta : {kPi - 1e-4f, kPi, kPi + 1e-4f}) {
    SCOPED_TRACE(theta);
    const glm::quat q = rotationFromAxisAngle(axis, theta);
    const AxisAngle aa = toAxisAngle(q);
    EXPECT_NEAR(aa.radians, kPi, 1e-4f + kTol);
    EXPECT_NEAR(std::abs(glm::dot(aa.axis, axis)), 1.0f, kTol);  // ±axis: same rotation at π
    EXPECT_TRUE(sameRotation(rotationFromAxisAngle(aa.axis, aa.radians), q, 1e-6f));
  }
}

TEST(ToAxisAngle, QAndMinusQGiveTheSameAxisAngle) {
  for (const glm::quat& q : randomQuats(100, 0.5f, 2.0f)) {
    const AxisAngle a = toAxisAngle(q);
    const AxisAngle b = toAxisAngle(-q);
    EXPECT_EQ(a.radians, b.radians);
    EXPECT_EQ(a.axis, b.axis);
    EXPECT_TRUE(sameRotation(rotationFromAxisAngle(a.axis, a.radians), q, 1e-6f));
  }
  // Exactly π (w = 0): q and -q have opposite vector parts; one canonical axis is chosen.
  const glm::quat halfTurn(0, 0, -0.6f, 0.8f);
  const AxisAngle a = toAxisAngle(halfTurn);
  const AxisAngle b = toAxisAngle(-halfTurn);
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_EQ(a.radians, b.radians);
  expectVecNear(a.axis, glm::vec3(0, 0.6f, -0.8f));  // first non-zero component positive
  EXPECT_NEAR(a.radians, kPi, kTol);
}

TEST(ToAxisAngle, ScaleInvariantAndZeroOrNonFinite) {
  const glm::quat q = rotationFromAxisAngle(glm::vec3(1, 0, 0), 0.7f);
  const AxisAngle scaled = toAxisAngle(5.0f * q);
  EXPECT_NEAR(scaled.radians, 0.7f, kTol);
  expectVecNear(scaled.axis, glm::vec3(1, 0, 0));
  const AxisAngle zero = toAxisAngle(glm::quat(0, 0, 0, 0));
  EXPECT_EQ(zero.axis, glm::vec3(1, 0, 0));
  EXPECT_EQ(zero.radians, 0.0f);
  EXPECT_TRUE(std::isnan(toAxisAngle(glm::quat(std::nanf(""), 0, 0, 0)).radians));
  EXPECT_TRUE(std::isnan(toAxisAngle(glm::quat(1, std::numeric_limits<float>::infinity(), 0, 0)).radians));
}

// ---- angleBetween / sameRotation ----

TEST(AngleBetween, KnownAnglesAndSymmetry) {
  const glm::quat a = rotationFromAxisAngle(glm::vec3(0, 0, 1), 0.25f);
  const glm::quat b = rotationFromAxisAngle(glm::vec3(0, 0, 1), 1.25f);
  EXPECT_NEAR(angleBetween(a, b), 1.0f, kTol);
  EXPECT_NEAR(angleBetween(b, a), 1.0f, kTol);
  EXPECT_NEAR(angleBetween(kOne, rotationFromAxisAngle(glm::vec3(1, 1, 1), 2.0f)), 2.0f, kTol);
  const std::vector<glm::quat> qs = randomQuats(100, 0.5f, 2.0f);
  for (size_t n = 0; n + 1 < qs.size(); n += 2) {
    const float ab = angleBetween(qs[n], qs[n + 1]);
    EXPECT_NEAR(ab, angleBetween(qs[n + 1], qs[n]), kTol);
    EXPECT_GE(ab, 0.0f);
    EXPECT_LE(ab, kPi);
  }
}

TEST(AngleBetween, QAndMinusQAreZeroApart) {
  for (const glm::quat& q : randomQuats(50, 0.5f, 2.0f)) {
    EXPECT_EQ(angleBetween(q, -q), 0.0f);
    EXPECT_NEAR(angleBetween(q, q), 0.0f, 1e-7f);
  }
}

TEST(AngleBetween, SmallAnglesAreAccurateWhereAcosOfDotIsNot) {
  const glm::quat a = glm::normalize(glm::quat(0.3f, -0.5f, 0.7f, 0.4f));
  const glm::quat b = a * rotationFromAxisAngle(glm::vec3(0.2f, 1, -0.4f), 1e-5f);
  EXPECT_NEAR(angleBetween(a, b), 1e-5f, 5e-7f);
  // The acos form cannot see this: |dot| rounds to 1 (or above, giving NaN).
  const float naive = 2.0f * std::acos(std::min(1.0f, std::abs(glm::dot(a, b))));
  EXPECT_GT(std::abs(naive - 1e-5f), 2e-6f);
}

TEST(AngleBetween, ScaleInvariantAndRejectsZero) {
  const glm::quat a = rotationFromAxisAngle(glm::vec3(0, 1, 0), 0.1f);
  const glm::quat b = rotationFromAxisAngle(glm::vec3(0, 1, 0), 0.6f);
  EXPECT_NEAR(angleBetween(4.0f * a, -0.5f * b), 0.5f, kTol);
  EXPECT_TRUE(std::isnan(angleBetween(glm::quat(0, 0, 0, 0), a)));
  EXPECT_TRUE(std::isnan(angleBetween(a, glm::quat(std::nanf(""), 0, 0, 0))));
}

TEST(SameRotation, UsesTheRotationAngleNotComponents) {
  const glm::quat q = rotationFromAxisAngle(glm::vec3(1, 2, 3), 1.0f);
  EXPECT_TRUE(sameRotation(q, -q, 0.0f));  // component-wise they differ completely
  EXPECT_TRUE(sameRotation(q, 2.0f * q, 1e-6f));
  const glm::quat r = q * rotationFromAxisAngle(glm::vec3(0, 1, 0), 1e-3f);
  EXPECT_TRUE(sameRotation(q, r, 2e-3f));
  EXPECT_FALSE(sameRotation(q, r, 5e-4f));
  EXPECT_FALSE(sameRotation(q, glm::quat(0, 0, 0, 0), 10.0f));
  EXPECT_FALSE(sameRotation(q, glm::quat(std::nanf(""), 0, 0, 0), 10.0f));
}

// ---- normalizedRotation ----

TEST(NormalizedRotation, NormalisesValidInput) {
  const std::optional<glm::quat> n = normalizedRotation(glm::quat(1, 2, 3, 4));
  ASSERT_TRUE(n.has_value());
  const float inv = 1.0f / std::sqrt(30.0f);
  expectQuatNear(*n, inv, 2 * inv, 3 * inv, 4 * inv);
  EXPECT_NEAR(glm::length(*n), 1.0f, kTol);
  expectQuatNear(normalizedRotation(glm::quat(2, 0, 0, 0)).value(), 1, 0, 0, 0, 0.0f);
  // Small but above the 1e-12 cut-off: still a direction.
  expectQuatNear(normalizedRotation(glm::quat(0, 0, 1e-11f, 0)).value(), 0, 0, 1, 0, 0.0f);
}

TEST(NormalizedRotation, RejectsZeroTinyAndNonFinite) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(normalizedRotation(glm::quat(0, 0, 0, 0)).has_value());
  EXPECT_FALSE(normalizedRotation(glm::quat(1e-13f, 0, 0, 0)).has_value());
  EXPECT_FALSE(normalizedRotation(glm::quat(std::nanf(""), 0, 0, 1)).has_value());
  EXPECT_FALSE(normalizedRotation(glm::quat(1, 0, inf, 0)).has_value());
  EXPECT_FALSE(normalizedRotation(glm::quat(1, 0, 0, -inf)).has_value());
}

// ---- quatFromGltf ----

TEST(QuatFromGltf, ConvertsXyzwToGlmWxyz) {
  const glm::quat q = quatFromGltf(std::array<double, 4>{0.1, 0.2, 0.3, 0.4});
  EXPECT_FLOAT_EQ(q.x, 0.1f);
  EXPECT_FLOAT_EQ(q.y, 0.2f);
  EXPECT_FLOAT_EQ(q.z, 0.3f);
  EXPECT_FLOAT_EQ(q.w, 0.4f);
  EXPECT_EQ(q, glm::quat(0.4f, 0.1f, 0.2f, 0.3f));
}

TEST(QuatFromGltf, QuarterTurnAboutZTurnsXToY) {
  const glm::quat q = quatFromGltf(std::array<double, 4>{0, 0, 0.7071068, 0.7071068});
  EXPECT_EQ(q, glm::quat(0.7071068f, 0, 0, 0.7071068f));
  EXPECT_TRUE(sameRotation(q, rotationFromAxisAngle(glm::vec3(0, 0, 1), kPi / 2), 1e-6f));
  expectVecNear(rotateBySandwich(q, glm::vec3(1, 0, 0)), glm::vec3(0, 1, 0));
  expectVecNear(q * glm::vec3(1, 0, 0), glm::vec3(0, 1, 0));
}

TEST(QuatFromGltf, PointerOverloadMatchesAndRejectsNull) {
  const std::vector<double> rotation = {0, 0, 0.7071068, 0.7071068};  // like tinygltf's node.rotation
  EXPECT_EQ(quatFromGltf(rotation.data()), quatFromGltf(std::array<double, 4>{0, 0, 0.7071068, 0.7071068}));
  EXPECT_THROW(quatFromGltf(static_cast<const double*>(nullptr)), std::invalid_argument);
}

// ---- formatWxyz ----

TEST(FormatWxyz, ScalarFirstWithCommas) {
  EXPECT_EQ(formatWxyz(kOne), "1,0,0,0");
  EXPECT_EQ(formatWxyz(glm::quat(0.5f, -0.5f, 0.25f, 0.125f)), "0.5,-0.5,0.25,0.125");
  EXPECT_EQ(formatWxyz(glm::quat(0.1f, 0, 0, 0)), "0.100000001,0,0,0");  // 9 digits show the float
}

TEST(FormatWxyz, RoundTripsEveryComponentExactly) {
  for (const glm::quat& q : randomQuats(200, 1e-3f, 1e3f)) {
    const std::string s = formatWxyz(q);
    const char* cursor = s.c_str();
    char* end = nullptr;
    float parsed[4];
    for (int n = 0; n < 4; ++n) {
      parsed[n] = std::strtof(cursor, &end);
      ASSERT_NE(end, cursor) << s;
      ASSERT_EQ(*end, n < 3 ? ',' : '\0') << s;
      cursor = end + 1;
    }
    EXPECT_EQ(glm::quat(parsed[0], parsed[1], parsed[2], parsed[3]), q) << s;
  }
}

}  // namespace
}  // namespace quatview
