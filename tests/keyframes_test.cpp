// Keyframe tests: slerpShortest, the sampling rules of KeyframeTrack (core/keyframes.h), squad, and the
// JSON keyframe files (app/keyframe_file.h). Rotations are compared with angleBetween (|dot|), never
// component-wise, except where a rule says the stored key is returned as it is (then bit for bit).
#include "core/keyframes.h"
#include "core/keyframe_file.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>
#include <glm/gtx/quaternion.hpp>  // glm::intermediate, glm::squad: an independent squad reference

#include "core/error.h"
#include "core/json_input.h"
#include "core/rotation.h"

namespace quatview {
namespace {

const double kPi = glm::pi<double>();
const glm::quat kIdentity(1.0f, 0.0f, 0.0f, 0.0f);

float radians(double degrees) { return static_cast<float>(degrees * kPi / 180.0); }

// Rotation by `degrees` about `axis` (any length).
glm::quat rot(const glm::vec3& axis, double degrees) { return rotationFromAxisAngle(axis, radians(degrees)); }

glm::dquat toDouble(const glm::quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); }

// Angle in radians of the rotation between a and b, in double (a reference for float results).
double angleBetweenDouble(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat r = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(glm::dvec3(r.x, r.y, r.z)), std::abs(r.w));
}

// Double-precision reference slerp, written differently from the code under test: the relative
// rotation a^-1 b (b negated when dot < 0) as axis and angle, turned by u of that angle.
glm::dquat referenceSlerp(const glm::quat& af, const glm::quat& bf, double u) {
  const glm::dquat a = glm::normalize(toDouble(af));
  glm::dquat b = glm::normalize(toDouble(bf));
  if (glm::dot(a, b) < 0.0) b = -b;
  const glm::dquat r = glm::conjugate(a) * b;
  const glm::dvec3 v(r.x, r.y, r.z);
  const double s = glm::length(v);
  if (s == 0.0) return a;
  const double half = std::atan2(s, r.w);  // half the rotation angle, in [0, π/2] since r.w >= 0
  const glm::dvec3 axis = v / s;
  const glm::dvec3 sv = axis * std::sin(u * half);
  return a * glm::dquat(std::cos(u * half), sv.x, sv.y, sv.z);
}

bool finite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

void expectUnit(const glm::quat& q, const std::string& what = "") {
  ASSERT_TRUE(finite(q)) << what << ": " << formatWxyz(q);
  EXPECT_NEAR(glm::length(toDouble(q)), 1.0, 1e-6) << what << ": " << formatWxyz(q);
}

void expectSameRotation(const glm::quat& actual, const glm::quat& expected, float tol, const std::string& what = "") {
  EXPECT_LE(angleBetween(actual, expected), tol)
      << what << ": " << formatWxyz(actual) << " vs " << formatWxyz(expected);
}

// Bit-for-bit equality (the "stored key as it is" rule).
void expectIdentical(const glm::quat& actual, const glm::quat& expected, const std::string& what = "") {
  const auto bits = [](float f) {
    std::uint32_t b = 0;
    std::memcpy(&b, &f, sizeof b);
    return b;
  };
  EXPECT_EQ(bits(actual.w), bits(expected.w)) << what;
  EXPECT_EQ(bits(actual.x), bits(expected.x)) << what;
  EXPECT_EQ(bits(actual.y), bits(expected.y)) << what;
  EXPECT_EQ(bits(actual.z), bits(expected.z)) << what;
  EXPECT_EQ(formatWxyz(actual), formatWxyz(expected)) << what;
}

// Deterministic random numbers (mt19937's output is fixed by the standard; the distributions are not).
class Random {
 public:
  explicit Random(std::uint32_t seed) : gen_(seed) {}
  double uniform() { return static_cast<double>(gen_()) / 4294967296.0; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // A uniformly distributed rotation (Shoemake's subgroup algorithm).
  glm::quat rotation() {
    const double u1 = uniform(), u2 = 2.0 * kPi * uniform(), u3 = 2.0 * kPi * uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return *normalizedRotation(glm::quat(static_cast<float>(b * std::cos(u3)), static_cast<float>(a * std::sin(u2)),
                                         static_cast<float>(a * std::cos(u2)), static_cast<float>(b * std::sin(u3))));
  }

 private:
  std::mt19937 gen_;
};

// ---------------------------------------------------------------------------------------------------
// slerpShortest

TEST(SlerpShortest, EndpointsReturnTheKeys) {
  const glm::quat a = rot({1, 2, 3}, 40);
  const glm::quat b = rot({-1, 0, 2}, 75);
  expectIdentical(slerpShortest(a, b, 0.0f), a, "t = 0");
  expectIdentical(slerpShortest(a, b, 1.0f), b, "t = 1");
  // b negated (dot < 0): t = 1 gives -b, which is b as a rotation (and the end of the path).
  expectIdentical(slerpShortest(a, -b, 0.0f), a, "t = 0, -b");
  expectIdentical(slerpShortest(a, -b, 1.0f), b, "t = 1, -b (negated back)");
  expectSameRotation(slerpShortest(a, b, 1e-7f), a, 1e-5f, "t -> 0");
  expectSameRotation(slerpShortest(a, b, 1.0f - 1e-7f), b, 1e-5f, "t -> 1");
}

TEST(SlerpShortest, HalfwayFromIdentityTo90AboutZIs45AboutZ) {
  // Seed's half-angle form: 90° about z is [cos 45°, sin 45°·z]; halfway is [cos 22.5°, sin 22.5°·z].
  const glm::quat quarter(static_cast<float>(std::cos(kPi / 4)), 0.0f, 0.0f, static_cast<float>(std::sin(kPi / 4)));
  const glm::quat expected(static_cast<float>(std::cos(kPi / 8)), 0.0f, 0.0f, static_cast<float>(std::sin(kPi / 8)));
  const glm::quat half = slerpShortest(kIdentity, quarter, 0.5f);
  expectSameRotation(half, expected, 1e-6f);
  const AxisAngle aa = toAxisAngle(half);
  EXPECT_NEAR(aa.radians, kPi / 4, 1e-6);
  EXPECT_NEAR(aa.axis.z, 1.0f, 1e-6f);
  // The same through a track, at a non-zero start time.
  const KeyframeTrack track({{1.0, kIdentity}, {3.0, quarter}});
  expectSameRotation(track.sample(2.0), expected, 1e-6f, "track");
}

TEST(SlerpShortest, ConstantAngularVelocity) {
  const glm::quat a = rot({0.3f, -1.0f, 0.4f}, 10);
  const glm::quat b = a * rot({1, 1, 0}, 170);  // 170° apart: dot = cos 85°, well defined
  const int n = 400;
  const double expectedStep = radians(170) / n;
  float lo = 10.0f, hi = -1.0f;
  glm::quat previous = slerpShortest(a, b, 0.0f);
  for (int k = 1; k <= n; ++k) {
    const glm::quat q = slerpShortest(a, b, static_cast<float>(k) / n);
    const float step = angleBetween(previous, q);
    lo = std::min(lo, step);
    hi = std::max(hi, step);
    previous = q;
  }
  EXPECT_LE(hi - lo, 1e-6f) << "steps between " << lo << " and " << hi;
  EXPECT_NEAR(lo, expectedStep, 1e-6);
  // Same over time through a track with uneven key times.
  const KeyframeTrack track({{-2.5, a}, {0.75, b}});
  lo = 10.0f, hi = -1.0f;
  previous = track.sample(-2.5);
  for (int k = 1; k <= n; ++k) {
    const glm::quat q = track.sample(-2.5 + 3.25 * k / n);
    const float step = angleBetween(previous, q);
    lo = std::min(lo, step);
    hi = std::max(hi, step);
    previous = q;
  }
  EXPECT_LE(hi - lo, 1e-6f) << "track steps between " << lo << " and " << hi;
}

TEST(SlerpShortest, TakesTheShorterArc) {
  // q and -q' give the same path as q and q'.
  Random random(7);
  for (int pair = 0; pair < 50; ++pair) {
    const glm::quat a = random.rotation(), b = random.rotation();
    for (int k = 0; k <= 20; ++k) {
      const float t = static_cast<float>(k) / 20.0f;
      expectSameRotation(slerpShortest(a, -b, t), slerpShortest(a, b, t), 1e-6f, "a, -b");
      expectSameRotation(slerpShortest(-a, b, t), slerpShortest(a, b, t), 1e-6f, "-a, b");
    }
  }
  // 300° about z as given (w = cos 150° < 0) is -60°: the path goes through -30°, not +150°.
  const glm::quat far = rot({0, 0, 1}, 300);
  ASSERT_LT(glm::dot(kIdentity, far), 0.0f);
  expectSameRotation(slerpShortest(kIdentity, far, 0.5f), rot({0, 0, 1}, -30), 1e-6f);
  const KeyframeTrack track({{0.0, kIdentity}, {1.0, far}});
  expectSameRotation(track.sample(0.5), rot({0, 0, 1}, -30), 1e-6f, "track");
}

TEST(SlerpShortest, UnitNormEverywhere) {
  Random random(11);
  for (int pair = 0; pair < 200; ++pair) {
    const glm::quat a = random.rotation(), b = random.rotation();
    for (int k = 0; k <= 16; ++k) expectUnit(slerpShortest(a, b, static_cast<float>(k) / 16.0f));
  }
}

TEST(SlerpShortest, NearlyEqualKeysFallBackWithoutNaN) {
  const glm::quat a = rot({1, -2, 0.5f}, 33);
  for (const double degrees : {0.0, 1e-6, 1e-4, 1e-3, 0.01, 0.5}) {
    const glm::quat b = a * rot({0.2f, 1.0f, -0.7f}, degrees);
    for (const glm::quat& other : {b, -b}) {  // -b: the fallback must come after the short-path check
      const glm::quat mid = slerpShortest(a, other, 0.5f);
      expectUnit(mid, "nearly equal, mid");
      const float total = angleBetween(a, b);
      EXPECT_NEAR(angleBetween(a, mid), total / 2, 1e-6f) << degrees << "°";
      EXPECT_NEAR(angleBetween(mid, b), total / 2, 1e-6f) << degrees << "°";
      for (int k = 0; k <= 8; ++k) expectUnit(slerpShortest(a, other, static_cast<float>(k) / 8.0f));
    }
  }
}

TEST(SlerpShortest, AntipodalKeysAreOneRotation) {
  // q and -q: the same rotation, so the path stays there (negating gives equal keys).
  Random random(3);
  for (int i = 0; i < 20; ++i) {
    const glm::quat q = random.rotation();
    for (int k = 0; k <= 10; ++k) {
      const glm::quat s = slerpShortest(q, -q, static_cast<float>(k) / 10.0f);
      expectUnit(s);
      expectSameRotation(s, q, 1e-6f);
    }
    const KeyframeTrack track({{0.0, q}, {1.0, -q}});
    expectSameRotation(track.sample(0.37), q, 1e-6f, "track");
  }
}

TEST(SlerpShortest, KeysExactly180DegreesApartTakeTheGivenSign) {
  // Identity and 180° about z, [0, 0, 0, 1]: dot = 0, no negation; the great circle from q0 towards
  // q1 as given, so the midpoint is 90° about +z, and [0, 0, 0, -1] (the same rotation) gives -90°.
  const glm::quat half(0.0f, 0.0f, 0.0f, 1.0f);
  ASSERT_EQ(glm::dot(kIdentity, half), 0.0f);
  expectSameRotation(slerpShortest(kIdentity, half, 0.5f), rot({0, 0, 1}, 90), 1e-6f, "+z");
  expectSameRotation(slerpShortest(kIdentity, -half, 0.5f), rot({0, 0, 1}, -90), 1e-6f, "-z");
  expectSameRotation(slerpShortest(half, kIdentity, 0.5f), rot({0, 0, 1}, 90), 1e-6f, "reversed");
  // Deterministic: the same call gives the same bits.
  expectIdentical(slerpShortest(kIdentity, half, 0.25f), slerpShortest(kIdentity, half, 0.25f));
  const KeyframeTrack track({{0.0, kIdentity}, {2.0, half}});
  expectSameRotation(track.sample(1.0), rot({0, 0, 1}, 90), 1e-6f, "track");
  // In general position (dot within rounding of 0): no NaN, the midpoint is 90° from both ends, and
  // the speed is constant.
  Random random(5);
  for (int i = 0; i < 50; ++i) {
    const glm::quat a = random.rotation();
    const glm::quat b = a * glm::quat(0.0f, glm::normalize(glm::vec3(random.rotation().x, 0.3f, -0.2f)));
    for (int k = 0; k <= 10; ++k) expectUnit(slerpShortest(a, b, static_cast<float>(k) / 10.0f));
    const glm::quat mid = slerpShortest(a, b, 0.5f);
    EXPECT_NEAR(angleBetween(a, mid), kPi / 2, 1e-5);
    EXPECT_NEAR(angleBetween(mid, b), kPi / 2, 1e-5);
    EXPECT_NEAR(angleBetween(a, slerpShortest(a, b, 0.25f)), kPi / 4, 1e-5);
  }
}

TEST(SlerpShortest, AgreesWithGlmSlerpWhereBothAreDefined) {
  // glm::slerp is defined (takes its sin formula) when dot < 1 - epsilon; keep away from the
  // fallback and compare as rotations.
  Random random(13);
  float worst = 0.0f;
  for (int pair = 0; pair < 500; ++pair) {
    const glm::quat a = random.rotation(), b = random.rotation();
    if (std::abs(glm::dot(a, b)) > 0.999f) continue;
    for (int k = 0; k <= 10; ++k) {
      const float t = static_cast<float>(k) / 10.0f;
      worst = std::max(worst, angleBetween(slerpShortest(a, b, t), glm::slerp(a, b, t)));
    }
  }
  std::cout << "largest angle difference from glm::slerp: " << worst << " rad\n";
  EXPECT_LE(worst, 1e-6f);
}

TEST(SlerpShortest, AgreesWithADoublePrecisionReference) {
  Random random(17);
  double worst = 0.0;
  auto check = [&](const glm::quat& a, const glm::quat& b) {
    for (int k = 0; k <= 32; ++k) {
      const float t = static_cast<float>(k) / 32.0f;
      const double error = angleBetweenDouble(toDouble(slerpShortest(a, b, t)), referenceSlerp(a, b, t));
      worst = std::max(worst, error);
    }
  };
  for (int pair = 0; pair < 2000; ++pair) check(random.rotation(), random.rotation());
  for (int pair = 0; pair < 200; ++pair) {  // the hard ends: nearly equal and nearly 180° apart
    const glm::quat a = random.rotation();
    check(a, a * rot({0.3f, 0.4f, 1.0f}, random.uniform(0.0, 0.01)));
    check(a, a * rot({0.3f, -0.4f, 1.0f}, 180.0 - random.uniform(0.0, 0.01)));
  }
  std::cout << "largest angle error against the double-precision reference: " << worst << " rad\n";
  ::testing::Test::RecordProperty("largest_angle_error_rad", std::to_string(worst));
  EXPECT_LE(worst, 2e-7);
}

// ---------------------------------------------------------------------------------------------------
// KeyframeTrack rules

TEST(KeyframeTrack, NoKeysIsAnError) {
  const KeyframeTrack empty;
  EXPECT_TRUE(empty.empty());
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_THROW(empty.sample(0.0), std::logic_error);
  EXPECT_EQ(empty.startTime(), 0.0);
  EXPECT_EQ(empty.endTime(), 0.0);
  EXPECT_EQ(empty.duration(), 0.0);
  const KeyframeTrack alsoEmpty(std::vector<Keyframe>{}, Interpolation::Squad, true);
  EXPECT_THROW(alsoEmpty.sample(1.0), std::logic_error);
  KeyframeTrack track;
  EXPECT_THROW(track.removeLast(), std::logic_error);
}

TEST(KeyframeTrack, OneKeyIsConstant) {
  const glm::quat q = rot({1, 1, 1}, 120);
  for (const Interpolation mode : {Interpolation::Slerp, Interpolation::Squad}) {
    for (const bool loop : {false, true}) {
      const KeyframeTrack track({{4.0, q}}, mode, loop);
      EXPECT_EQ(track.duration(), 0.0);
      for (const double t : {-1e9, 0.0, 3.999, 4.0, 4.001, 1e9}) expectIdentical(track.sample(t), q);
    }
  }
}

TEST(KeyframeTrack, ClampsOutsideTheKeys) {
  const glm::quat a = rot({1, 0, 0}, 30), b = rot({0, 1, 0}, 60), c = rot({0, 0, 1}, 90);
  for (const Interpolation mode : {Interpolation::Slerp, Interpolation::Squad}) {
    const KeyframeTrack track({{1.0, a}, {2.0, b}, {4.0, c}}, mode);
    EXPECT_EQ(track.startTime(), 1.0);
    EXPECT_EQ(track.endTime(), 4.0);
    EXPECT_EQ(track.duration(), 3.0);
    for (const double t : {-1e300, -3.0, 0.0, 0.999999}) expectIdentical(track.sample(t), a, "before");
    for (const double t : {4.000001, 5.0, 1e300}) expectIdentical(track.sample(t), c, "after");
  }
}

TEST(KeyframeTrack, ExactKeyTimesReturnTheStoredKeysBitForBit) {
  Random random(19);
  std::vector<Keyframe> keys;
  double t = -0.3;
  for (int i = 0; i < 12; ++i) {
    glm::quat q = random.rotation();
    if (i % 3 == 1) q = -q;  // a sign the interpolation would flip must still come back as stored
    keys.push_back({t, q});
    t += random.uniform(0.01, 2.0);
  }
  for (const Interpolation mode : {Interpolation::Slerp, Interpolation::Squad}) {
    for (const bool loop : {false, true}) {
      const KeyframeTrack track(keys, mode, loop);
      for (std::size_t i = 0; i < keys.size(); ++i) {
        if (loop && i + 1 == keys.size()) continue;  // with loop on, endTime() wraps to the first key
        expectIdentical(track.sample(keys[i].time), keys[i].orientation, "key " + std::to_string(i));
        expectIdentical(track.keys()[i].orientation, keys[i].orientation, "stored");
      }
    }
  }
}

TEST(KeyframeTrack, LoopWrapsTimeIntoThePeriod) {
  const glm::quat a = rot({1, 0, 0}, 0), b = rot({0, 1, 0}, 90), c = rot({1, 0, 1}, 45);
  KeyframeTrack track({{2.0, a}, {3.0, b}, {4.5, c}}, Interpolation::Slerp, true);
  EXPECT_TRUE(track.loops());
  const double period = 2.5;
  // The end time starts the next period: the first key, and periodic from there on.
  expectIdentical(track.sample(4.5), a, "end -> first key");
  expectIdentical(track.sample(4.5 + 3 * period), a, "3 periods on");
  expectIdentical(track.sample(3.0 + period), b, "a key one period on");
  expectIdentical(track.sample(3.0 - 7 * period), b, "a key 7 periods back");
  for (const double t : {2.1, 2.5, 3.3, 4.4999}) {
    for (const int k : {-40, -3, -1, 1, 2, 17, 1000}) {
      expectSameRotation(track.sample(t + k * period), track.sample(t), 1e-5f,
                         "t = " + std::to_string(t) + " + " + std::to_string(k) + " periods");
    }
  }
  // After the last key it starts again at the first (a jump when they differ).
  expectSameRotation(track.sample(4.5 - 1e-9), c, 1e-6f, "just before the end");
  expectSameRotation(track.sample(4.5 + 1e-9), a, 1e-6f, "just after the end");
  // Looping off: clamp.
  track.setLoop(false);
  EXPECT_FALSE(track.loops());
  expectIdentical(track.sample(4.5), c);
  expectIdentical(track.sample(7.0), c);
  expectIdentical(track.sample(-100.0), a);
}

TEST(KeyframeTrack, RejectsBadKeys) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(KeyframeTrack({{0.0, kIdentity}, {0.0, kIdentity}}), std::invalid_argument);  // equal times
  EXPECT_THROW(KeyframeTrack({{1.0, kIdentity}, {0.5, kIdentity}}), std::invalid_argument);  // decreasing
  EXPECT_THROW(KeyframeTrack({{inf, kIdentity}}), std::invalid_argument);
  EXPECT_THROW(KeyframeTrack({{std::nan(""), kIdentity}}), std::invalid_argument);
  EXPECT_THROW(KeyframeTrack({{0.0, glm::quat(0, 0, 0, 0)}}), std::invalid_argument);
  EXPECT_THROW(KeyframeTrack({{0.0, glm::quat(nan, 0, 0, 0)}}), std::invalid_argument);
  try {
    const KeyframeTrack track({{0.0, kIdentity}, {2.0, kIdentity}, {2.0, kIdentity}});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "KeyframeTrack: key 2: time 2 is not greater than the previous key's time 2");
  }
  KeyframeTrack track;
  track.add(1.0, kIdentity);
  EXPECT_THROW(track.add(1.0, kIdentity), std::invalid_argument);
  EXPECT_THROW(track.add(2.0, glm::quat(0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(track.sample(std::nan("")), std::invalid_argument);
  EXPECT_THROW(track.sample(inf), std::invalid_argument);
  EXPECT_EQ(track.size(), 1u);  // failed adds leave the track as it was
}

TEST(KeyframeTrack, NormalisesNonUnitKeysAndKeepsUnitOnes) {
  const glm::quat unit = rot({2, -1, 5}, 77);
  const KeyframeTrack track({{0.0, glm::quat(2.0f, 0.0f, 0.0f, 0.0f)}, {1.0, unit}, {2.0, unit * 3.0f}});
  expectIdentical(track.keys()[0].orientation, kIdentity, "2 -> 1");
  expectIdentical(track.keys()[1].orientation, unit, "unit kept as given");
  expectUnit(track.keys()[2].orientation);
  expectSameRotation(track.keys()[2].orientation, unit, 1e-6f);
}

TEST(KeyframeTrack, AddAndRemoveLast) {
  const glm::quat a = rot({0, 0, 1}, 0), b = rot({0, 0, 1}, 90), c = rot({0, 1, 0}, 90);
  KeyframeTrack track;
  track.add(0.0, a);
  track.add(1.0, b);
  track.add(2.0, c);
  EXPECT_EQ(track.size(), 3u);
  EXPECT_EQ(track.endTime(), 2.0);
  track.setInterpolation(Interpolation::Squad);
  const KeyframeTrack built({{0.0, a}, {1.0, b}, {2.0, c}}, Interpolation::Squad);
  for (const double t : {0.2, 0.5, 1.3, 1.9}) expectIdentical(track.sample(t), built.sample(t), "add = construct");
  track.removeLast();
  EXPECT_EQ(track.size(), 2u);
  EXPECT_EQ(track.endTime(), 1.0);
  expectIdentical(track.sample(5.0), b);
  const KeyframeTrack two({{0.0, a}, {1.0, b}}, Interpolation::Squad);
  for (const double t : {0.2, 0.5, 0.8}) expectIdentical(track.sample(t), two.sample(t), "squad controls rebuilt");
  track.removeLast();
  track.removeLast();
  EXPECT_TRUE(track.empty());
  EXPECT_THROW(track.sample(0.0), std::logic_error);
}

// add() and removeLast() update the squad controls in O(1) (only the last two depend on a new key):
// a track built key by key, with removals in between, samples bit for bit like one constructed whole.
TEST(KeyframeTrack, IncrementalSquadEqualsConstructed) {
  Random random(41);
  KeyframeTrack track({}, Interpolation::Squad);
  std::vector<Keyframe> keys;
  double t = 0;
  for (int step = 0; step < 60; ++step) {
    if (step % 7 == 6 && !keys.empty()) {
      track.removeLast();
      keys.pop_back();
    } else {
      t += random.uniform(0.1, 2.0);
      const glm::quat q = step % 3 ? -random.rotation() : random.rotation();  // signs to align
      track.add(t, q);
      keys.push_back({t, q});
    }
    if (keys.size() < 2) continue;
    const KeyframeTrack built(keys, Interpolation::Squad);
    for (int k = 0; k <= 40; ++k) {
      const double s = built.startTime() + built.duration() * k / 40.0;
      expectIdentical(track.sample(s), built.sample(s), "step " + std::to_string(step));
    }
  }
}

// ---------------------------------------------------------------------------------------------------
// Squad

std::vector<Keyframe> curvyKeys() {
  return {{0.0, rot({1, 0, 0}, 0)},
          {1.0, rot({1, 0, 0}, 70)},
          {2.0, rot({1, 0, 0}, 70) * rot({0, 1, 0}, 80)},
          {3.0, rot({0, 1, 1}, 150)},
          {4.0, rot({0, 0, 1}, -40)}};
}

TEST(Squad, PassesThroughItsKeys) {
  const std::vector<Keyframe> keys = curvyKeys();
  const KeyframeTrack track(keys, Interpolation::Squad);
  for (const Keyframe& key : keys) {
    expectIdentical(track.sample(key.time), key.orientation, "at the key");
    expectSameRotation(track.sample(key.time - 1e-9), key.orientation, 1e-6f, "just before");
    expectSameRotation(track.sample(key.time + 1e-9), key.orientation, 1e-6f, "just after");
  }
  for (int k = 0; k <= 400; ++k) expectUnit(track.sample(4.0 * k / 400));
}

// Angular velocity (body frame, rad/s) of the track just before and just after `time`.
std::pair<glm::vec3, glm::vec3> velocities(const KeyframeTrack& track, double time, double h) {
  const glm::quat q = track.sample(time);
  const AxisAngle before = toAxisAngle(glm::conjugate(track.sample(time - h)) * q);
  const AxisAngle after = toAxisAngle(glm::conjugate(q) * track.sample(time + h));
  return {before.axis * (before.radians / static_cast<float>(h)), after.axis * (after.radians / static_cast<float>(h))};
}

TEST(Squad, MatchesGlmIntermediateAndSquadInDouble) {
  // GLM's own Shoemake squad (gtx/quaternion: intermediate() = exp(-(log(q+ q^-1) + log(q- q^-1))/4) q,
  // the same control point written on the other side; squad() with mix, which does not flip signs),
  // in double, on the sign-aligned keys with the end keys as their own neighbours.
  Random random(29);
  std::vector<Keyframe> keys = curvyKeys();
  double t = keys.back().time;
  for (int i = 0; i < 30; ++i) keys.push_back({t += random.uniform(0.1, 3.0), random.rotation()});
  const KeyframeTrack track(keys, Interpolation::Squad);
  std::vector<glm::dquat> a;
  for (const Keyframe& key : keys) {
    glm::dquat q = toDouble(key.orientation);
    if (!a.empty() && glm::dot(a.back(), q) < 0.0) q = -q;
    a.push_back(q);
  }
  const std::size_t n = a.size();
  std::vector<glm::dquat> s;
  for (std::size_t i = 0; i < n; ++i)
    s.push_back(glm::intermediate(a[i == 0 ? 0 : i - 1], a[i], a[i + 1 < n ? i + 1 : i]));
  double worst = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    for (int k = 1; k < 16; ++k) {
      const double u = k / 16.0;
      const glm::dquat expected = glm::squad(a[i], a[i + 1], s[i], s[i + 1], u);
      const double time = keys[i].time + u * (keys[i + 1].time - keys[i].time);
      worst = std::max(worst, angleBetweenDouble(toDouble(track.sample(time)), glm::normalize(expected)));
    }
  }
  std::cout << "largest squad angle error against glm::squad in double: " << worst << " rad\n";
  EXPECT_LE(worst, 2e-7);
}

TEST(Squad, AngularVelocityIsContinuousThroughTheKeys) {
  const std::vector<Keyframe> keys = curvyKeys();
  const KeyframeTrack squad(keys, Interpolation::Squad);
  const KeyframeTrack slerp(keys, Interpolation::Slerp);
  const double h = 1e-3;
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const auto [before, after] = velocities(squad, keys[i].time, h);
    EXPECT_LE(glm::length(after - before), 0.02f * glm::length(after)) << "squad at key " << i;
    // The proof that the check can fail: slerp's velocity jumps at the same keys.
    const auto [slerpBefore, slerpAfter] = velocities(slerp, keys[i].time, h);
    EXPECT_GT(glm::length(slerpAfter - slerpBefore), 0.2f * glm::length(slerpAfter)) << "slerp at key " << i;
  }
}

TEST(Squad, UniformTurnsAboutOneAxisAreSlerpInside) {
  // Keys a fixed 50° apart about one axis: s_i = q_i for the inner keys, so the inner segment is slerp.
  const glm::vec3 axis(0.2f, -0.5f, 1.0f);
  std::vector<Keyframe> keys;
  keys.reserve(4);
  for (int i = 0; i < 4; ++i) keys.push_back({static_cast<double>(i), rot(axis, 50.0 * i)});
  const KeyframeTrack squad(keys, Interpolation::Squad), slerp(keys, Interpolation::Slerp);
  for (int k = 1; k < 20; ++k) {
    const double t = 1.0 + k / 20.0;
    expectSameRotation(squad.sample(t), slerp.sample(t), 2e-6f, "t = " + std::to_string(t));
  }
  // The end segments stay on the same axis (they only ease).
  for (int k = 1; k < 20; ++k) {
    const AxisAngle aa = toAxisAngle(glm::conjugate(keys[0].orientation) * squad.sample(k / 20.0));
    EXPECT_NEAR(std::abs(glm::dot(aa.axis, glm::normalize(axis))), 1.0f, 1e-5f);
  }
}

TEST(Squad, SignAlignedFirst) {
  std::vector<Keyframe> keys = curvyKeys();
  const KeyframeTrack reference(keys, Interpolation::Squad);
  keys[1].orientation = -keys[1].orientation;
  keys[3].orientation = -keys[3].orientation;
  const KeyframeTrack flipped(keys, Interpolation::Squad);
  for (int k = 0; k <= 80; ++k) {
    const double t = 4.0 * k / 80;
    expectSameRotation(flipped.sample(t), reference.sample(t), 1e-6f, "t = " + std::to_string(t));
  }
}

TEST(Squad, DegenerateKeysGiveNoNaN) {
  const glm::quat q = rot({1, 2, 3}, 20);
  const glm::quat half(0.0f, 0.0f, 0.0f, 1.0f);  // 180° about z from the identity: dot = 0
  const std::vector<std::vector<Keyframe>> cases = {
      {{0.0, q}, {1.0, -q}, {2.0, q}},                                 // antipodal: one rotation
      {{0.0, q}, {1.0, q}, {2.0, q}},                                  // equal
      {{0.0, q}, {1.0, q * rot({0, 1, 0}, 1e-5)}, {2.0, q}},           // nearly equal
      {{0.0, kIdentity}, {1.0, half}, {2.0, kIdentity}},               // 180° apart, there and back
      {{0.0, kIdentity}, {1.0, half}, {2.0, half * half}},             // 180° steps
      {{0.0, kIdentity}, {1.0, half}, {2.0, kIdentity}, {3.0, half}},  // s_1 = -s_2: antipodal controls
      {{0.0, q}, {0.001, q * rot({1, 0, 0}, 90)}, {50.0, kIdentity}},  // very uneven spacing
  };
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const KeyframeTrack track(cases[c], Interpolation::Squad);
    for (int k = 0; k <= 200; ++k) {
      const double t = track.startTime() + track.duration() * k / 200;
      expectUnit(track.sample(t), "case " + std::to_string(c) + ", t = " + std::to_string(t));
    }
    for (const Keyframe& key : cases[c]) expectIdentical(track.sample(key.time), key.orientation);
  }
  // q, -q, q: constant.
  const KeyframeTrack constant(cases[0], Interpolation::Squad);
  for (int k = 0; k <= 20; ++k) expectSameRotation(constant.sample(k / 10.0), q, 1e-6f);
}

TEST(Squad, SelectedPerTrack) {
  KeyframeTrack track(curvyKeys());
  EXPECT_EQ(track.interpolation(), Interpolation::Slerp);
  const glm::quat slerped = track.sample(1.3);
  track.setInterpolation(Interpolation::Squad);
  EXPECT_EQ(track.interpolation(), Interpolation::Squad);
  EXPECT_GT(angleBetween(track.sample(1.3), slerped), 1e-3f);
  expectSameRotation(slerped, KeyframeTrack(curvyKeys()).sample(1.3), 0.0f, "another track is not affected");
}

// ---------------------------------------------------------------------------------------------------
// Keyframe files

std::string outputPath(const std::string& name) {
  return std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/keyframes_" + name + ".json";
}

std::string writeText(const std::string& name, const std::string& text) {
  std::string path = outputPath(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(KeyframeFile, ReadsTheIssueExample) {
  const std::string path = writeText("example", R"({"interpolation": "slerp", "keyframes": [
        {"time": 0, "orientation": [1,0,0,0]}, {"time": 2, "axis_angle": [0,0,1,90]}]})");
  std::vector<std::string> warnings;
  const KeyframeTrack track = readKeyframes(path, warnings);
  EXPECT_TRUE(warnings.empty());
  ASSERT_EQ(track.size(), 2u);
  EXPECT_EQ(track.interpolation(), Interpolation::Slerp);
  EXPECT_FALSE(track.loops());
  EXPECT_EQ(track.keys()[0].time, 0.0);
  EXPECT_EQ(track.keys()[1].time, 2.0);
  expectIdentical(track.keys()[0].orientation, kIdentity);
  expectSameRotation(track.keys()[1].orientation, rot({0, 0, 1}, 90), 1e-7f);
  expectSameRotation(track.sample(1.0), rot({0, 0, 1}, 45), 1e-6f);
}

TEST(KeyframeFile, ReadsOptionsAndAxisAngles) {
  const std::string path = writeText("options", R"({"keyframes": [
        {"time": -1.5, "axis_angle": [0, 2, 0, -30]}, {"axis_angle": [1, 1, 0, 810], "time": 0.25}],
        "loop": true, "interpolation": "squad"})");
  std::vector<std::string> warnings;
  const KeyframeTrack track = readKeyframes(path, warnings);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(track.interpolation(), Interpolation::Squad);
  EXPECT_TRUE(track.loops());
  EXPECT_EQ(track.startTime(), -1.5);
  expectSameRotation(track.keys()[0].orientation, rot({0, 1, 0}, -30), 1e-7f);
  expectSameRotation(track.keys()[1].orientation, rot({1, 1, 0}, 90), 1e-6f);  // 810° = 720° + 90°
  // Defaults: slerp, no loop.
  std::vector<std::string> none;
  const KeyframeTrack plain =
      readKeyframes(writeText("defaults", R"({"keyframes": [{"time": 1, "orientation": [1,0,0,0]}]})"), none);
  EXPECT_EQ(plain.interpolation(), Interpolation::Slerp);
  EXPECT_FALSE(plain.loops());
}

TEST(KeyframeFile, NormalisesNonUnitOrientationsWithAWarning) {
  const std::string path = writeText("nonunit", R"({"keyframes": [
        {"time": 0, "orientation": [2, 0, 0, 0]}, {"time": 1, "orientation": [0.70710677, 0, 0, 0.70710677]},
        {"time": 2, "orientation": [0, 3, 0, 4]}]})");
  std::vector<std::string> warnings{"an earlier warning"};
  const KeyframeTrack track = readKeyframes(path, warnings);
  ASSERT_EQ(warnings.size(), 3u);
  EXPECT_EQ(warnings[0], "an earlier warning");
  EXPECT_EQ(warnings[1], "keyframes[0].orientation: not a unit quaternion (norm 2), normalised");
  EXPECT_EQ(warnings[2], "keyframes[2].orientation: not a unit quaternion (norm 5), normalised");
  expectIdentical(track.keys()[0].orientation, kIdentity);
  expectIdentical(track.keys()[2].orientation, glm::quat(0.0f, 0.6f, 0.0f, 0.8f));
  expectUnit(track.keys()[1].orientation);
}

struct BadFile {
  const char* name;
  const char* json;
  const char* where;
  const char* reason;
};

// gtest prints the parameter of a failing case with this (instead of its bytes).
void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.name << ": " << bad.json; }

class KeyframeFileErrors : public ::testing::TestWithParam<BadFile> {};

TEST_P(KeyframeFileErrors, NameTheKeyAndField) {
  const BadFile& bad = GetParam();
  const std::string path = writeText(std::string("bad_") + bad.name, bad.json);
  std::vector<std::string> warnings;
  try {
    readKeyframes(path, warnings);
    ADD_FAILURE() << "no error for " << bad.json;
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_EQ(e.where(), bad.where);
    EXPECT_EQ(e.reason(), bad.reason);
    EXPECT_EQ(std::string(e.what()),
              path + (std::string(bad.where).empty() ? "" : std::string(": ") + bad.where) + ": " + bad.reason);
  }
  EXPECT_TRUE(warnings.empty()) << "no warnings from a file that fails";
}

const BadFile kBadFiles[] = {
    {"unknown_top_field", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}], "speed": 2})", "speed",
     "unknown field (expected interpolation, loop or keyframes)"},
    {"unknown_key_field",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1, "rotation": [1,0,0,0]}]})",
     "keyframes[1].rotation", "unknown field (expected time, orientation or axis_angle)"},
    {"missing_time", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"orientation": [1,0,0,0]}]})",
     "keyframes[1].time", "is missing"},
    {"equal_times", R"({"keyframes": [{"time": 2, "orientation": [1,0,0,0]}, {"time": 2, "orientation": [1,0,0,0]}]})",
     "keyframes[1].time", "is 2, not greater than the previous key's time 2"},
    {"decreasing_times",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1.5, "orientation": [1,0,0,0]},
       {"time": -0.25, "orientation": [1,0,0,0]}]})",
     "keyframes[2].time", "is -0.25, not greater than the previous key's time 1.5"},
    {"zero_quaternion",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1, "orientation": [0,0,0,0]}]})",
     "keyframes[1].orientation", "is a zero quaternion (norm 0), not a rotation"},
    {"tiny_quaternion", R"({"keyframes": [{"time": 0, "orientation": [1e-13,0,0,0]}]})", "keyframes[0].orientation",
     "is a zero quaternion (norm 1e-13), not a rotation"},
    {"nan_string_time",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": "NaN", "orientation": [1,0,0,0]}]})",
     "keyframes[1].time", "must be a number (found string)"},
    {"nan_string_component", R"({"keyframes": [{"time": 0, "orientation": [1,0,"NaN",0]}]})",
     "keyframes[0].orientation[2]", "must be a number (found string)"},
    {"overflow_time",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1e999, "orientation": [1,0,0,0]}]})",
     "keyframes[1].time", "must be a finite number (number overflow parsing '1e999')"},
    {"overflow_component",
     R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1, "orientation": [1,0,-1e999,0]}]})",
     "keyframes[1].orientation[2]", "must be a finite number (number overflow parsing '-1e999')"},
    {"overflow_angle", R"({"keyframes": [{"time": 0, "axis_angle": [0,0,1,1E+400]}]})", "keyframes[0].axis_angle[3]",
     "must be a finite number (number overflow parsing '1E+400')"},
    {"bool_time", R"({"keyframes": [{"time": true, "orientation": [1,0,0,0]}]})", "keyframes[0].time",
     "must be a number (found boolean)"},
    {"null_time", R"({"keyframes": [{"time": null, "orientation": [1,0,0,0]}]})", "keyframes[0].time",
     "must be a number (found null)"},
    {"orientation_not_array", R"({"keyframes": [{"time": 0, "orientation": "1,0,0,0"}]})", "keyframes[0].orientation",
     "must be an array of 4 numbers [w, x, y, z]"},
    {"orientation_three", R"({"keyframes": [{"time": 0, "orientation": [1,0,0]}]})", "keyframes[0].orientation",
     "must be an array of 4 numbers [w, x, y, z]"},
    {"axis_angle_object", R"({"keyframes": [{"time": 0, "axis_angle": {"x": 1}}]})", "keyframes[0].axis_angle",
     "must be an array of 4 numbers [x, y, z, degrees]"},
    {"axis_angle_nested", R"({"keyframes": [{"time": 0, "axis_angle": [[0],0,1,90]}]})", "keyframes[0].axis_angle[0]",
     "must be a number (found array)"},
    {"zero_axis", R"({"keyframes": [{"time": 0, "axis_angle": [0,0,0,90]}]})", "keyframes[0].axis_angle",
     "has a zero axis"},
    {"both_forms", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0], "axis_angle": [0,0,1,90]}]})",
     "keyframes[0]", "has both orientation and axis_angle (give one)"},
    {"neither_form", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, {"time": 1}]})", "keyframes[1]",
     "needs orientation [w, x, y, z] or axis_angle [x, y, z, degrees]"},
    {"bad_interpolation", R"({"interpolation": "cubic", "keyframes": [{"time": 0, "orientation": [1,0,0,0]}]})",
     "interpolation", "\"cubic\" is not \"slerp\" or \"squad\""},
    {"interpolation_number", R"({"interpolation": 1, "keyframes": [{"time": 0, "orientation": [1,0,0,0]}]})",
     "interpolation", "must be \"slerp\" or \"squad\" (found number)"},
    {"loop_string", R"({"loop": "yes", "keyframes": [{"time": 0, "orientation": [1,0,0,0]}]})", "loop",
     "must be true or false (found string)"},
    {"no_keyframes", R"({"interpolation": "slerp"})", "keyframes", "is missing"},
    {"keyframes_object", R"({"keyframes": {"time": 0}})", "keyframes", "must be an array (found object)"},
    {"keyframes_empty", R"({"keyframes": []})", "keyframes", "has no keys (at least one is needed)"},
    {"key_not_object", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}, [1, 1,0,0,0]]})", "keyframes[1]",
     "must be an object (found array)"},
    {"not_an_object", R"([{"time": 0, "orientation": [1,0,0,0]}])", "",
     "a keyframe file is a JSON object with a \"keyframes\" array"},
    {"syntax", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]},]})", "",
     "invalid JSON: parse error at line 1, column 54: syntax error while parsing value - unexpected ']'; expected '[', "
     "'{', or a literal"},
};

INSTANTIATE_TEST_SUITE_P(Bad, KeyframeFileErrors, ::testing::ValuesIn(kBadFiles),
                         [](const ::testing::TestParamInfo<BadFile>& param) { return std::string(param.param.name); });

TEST(KeyframeFile, MissingFileIsAnInputError) {
  std::vector<std::string> warnings;
  const std::string path = outputPath("does_not_exist_anywhere");
  std::remove(path.c_str());
  try {
    readKeyframes(path, warnings);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "");
    EXPECT_EQ(e.reason(), "cannot open: No such file or directory");
  }
}

TEST(KeyframeFile, RoundTripIsExact) {
  Random random(23);
  std::vector<Keyframe> keys{{0.0, kIdentity}, {0.1, rot({0, 0, 1}, 90)}};
  double t = 0.1;
  for (int i = 0; i < 40; ++i) {
    t += random.uniform(1e-6, 3.0);
    keys.push_back({t, i % 2 ? -random.rotation() : random.rotation()});
  }
  for (const Interpolation mode : {Interpolation::Slerp, Interpolation::Squad}) {
    for (const bool loop : {false, true}) {
      const KeyframeTrack track(keys, mode, loop);
      const std::string path = outputPath(std::string("roundtrip_") +
                                          (mode == Interpolation::Squad ? "squad" : "slerp") + (loop ? "_loop" : ""));
      writeKeyframes(path, track);
      std::vector<std::string> warnings;
      const KeyframeTrack back = readKeyframes(path, warnings);
      EXPECT_TRUE(warnings.empty()) << warnings.front();
      EXPECT_EQ(back.interpolation(), mode);
      EXPECT_EQ(back.loops(), loop);
      ASSERT_EQ(back.size(), track.size());
      for (std::size_t i = 0; i < track.size(); ++i) {
        EXPECT_EQ(back.keys()[i].time, track.keys()[i].time) << i;
        expectIdentical(back.keys()[i].orientation, track.keys()[i].orientation, "key " + std::to_string(i));
      }
      for (int k = 0; k <= 50; ++k) {
        const double s = track.startTime() + track.duration() * k / 50;
        expectIdentical(back.sample(s), track.sample(s), "sample");
      }
    }
  }
  // The text: w, x, y, z, each float in its fewest round-trip digits.
  const std::string path = outputPath("roundtrip_text");
  writeKeyframes(path, KeyframeTrack({{0.0, kIdentity}, {2.5, rot({0, 0, 1}, 90)}}, Interpolation::Squad, true));
  EXPECT_EQ(readText(path),
            "{\n"
            "  \"interpolation\": \"squad\",\n"
            "  \"loop\": true,\n"
            "  \"keyframes\": [\n"
            "    {\"time\": 0.0, \"orientation\": [1.0, 0.0, 0.0, 0.0]},\n"
            "    {\"time\": 2.5, \"orientation\": [0.70710677, 0.0, 0.0, 0.70710677]}\n"
            "  ]\n"
            "}\n");
}

TEST(KeyframeFile, WriteFailures) {
  const KeyframeTrack track({{0.0, kIdentity}});
  const std::string missing = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/no/such/folder/keys.json";
  try {
    writeKeyframes(missing, track);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot write: No such file or directory (its folder does not exist)");
  }
  EXPECT_THROW(writeKeyframes(outputPath("empty"), KeyframeTrack()), std::invalid_argument);
  // A directory in the way is never written through.
  const std::string folder = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/keyframes_a_folder";
  mkdir(folder.c_str(), 0755);
  EXPECT_THROW(writeKeyframes(folder, track), InputError);
}

// Ctrl+S over an existing file: a write that fails leaves the previous file as it was. The temporary
// beside the target (".NAME.XXXXXX", 8 bytes longer) cannot be made when the target's name is 250
// bytes long (names end at 255), which fails even for root; the target itself can exist.
TEST(KeyframeFile, AFailedWriteKeepsThePreviousFile) {
  const std::string target = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/" + std::string(245, 'k') + ".json";
  const std::string before = R"({"keyframes": [{"time": 0, "orientation": [1, 0, 0, 0]}]})";
  std::ofstream(target, std::ios::binary) << before;
  ASSERT_EQ(readText(target), before);
  EXPECT_THROW(writeKeyframes(target, KeyframeTrack({{0.0, rot({0, 1, 0}, 30)}, {1.0, kIdentity}})), SystemError);
  EXPECT_EQ(readText(target), before);
  std::remove(target.c_str());
  // And a write that succeeds replaces it whole.
  const std::string path = outputPath("replaced");
  std::ofstream(path, std::ios::binary) << std::string(100000, 'x');
  writeKeyframes(path, KeyframeTrack({{0.0, kIdentity}}));
  std::vector<std::string> warnings;
  EXPECT_EQ(readKeyframes(path, warnings).size(), 1u);
}

// A FIFO (or any file that is not regular) is refused before it is opened: reading never blocks.
TEST(KeyframeFile, AFifoIsRefusedWithoutBlocking) {
  const std::string path = outputPath("fifo");
  std::remove(path.c_str());
  ASSERT_EQ(mkfifo(path.c_str(), 0600), 0);
  std::vector<std::string> warnings;
  try {
    readKeyframes(path, warnings);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "cannot open: a FIFO");
  }
  std::remove(path.c_str());
}

// Many keys read in one pass (nlohmann's callback parser, used before, was quadratic in the keys).
TEST(KeyframeFile, ManyKeys) {
  std::string text = R"({"interpolation": "squad", "keyframes": [)";
  const int n = 50000;
  for (int i = 0; i < n; ++i)
    text += std::string(i ? "," : "") + R"({"time": )" + std::to_string(i) + R"(, "axis_angle": [0, 1, 0, )" +
            std::to_string(i % 360) + "]}";
  text += "]}";
  std::vector<std::string> warnings;
  const KeyframeTrack track = readKeyframes(writeText("many", text), warnings);
  ASSERT_EQ(track.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(track.endTime(), n - 1.0);
  expectSameRotation(track.keys()[n - 1].orientation, rot({0, 1, 0}, (n - 1) % 360), 1e-6f);
}

// Valid JSON of the wrong shape, and the budgets of the JSON reader (app/json_input.h).
TEST(KeyframeFile, WrongTypesAndDepth) {
  const auto errorOf = [](const std::string& name, const std::string& json) {
    std::vector<std::string> warnings;
    try {
      readKeyframes(writeText(name, json), warnings);
    } catch (const InputError& e) {
      return e.where() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf("types_string", R"("keyframes")"), ": a keyframe file is a JSON object with a \"keyframes\" array");
  EXPECT_EQ(errorOf("types_number_key", R"({"keyframes": [3]})"), "keyframes[0]: must be an object (found number)");
  EXPECT_EQ(errorOf("types_null_keys", R"({"keyframes": null})"), "keyframes: must be an array (found null)");
  EXPECT_EQ(errorOf("types_twice", R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0]}], "keyframes": []})"),
            "keyframes: is given twice");
  EXPECT_EQ(errorOf("types_time_array", R"({"keyframes": [{"time": [0], "orientation": [1,0,0,0]}]})"),
            "keyframes[0].time: must be a number (found array)");
  EXPECT_EQ(
      errorOf("empty_file", ""),
      ": invalid JSON: parse error at line 1, column 1: syntax error while parsing value - unexpected end of input; "
      "expected '[', '{', or a literal");
  const std::string deep = R"({"keyframes": [{"time": 0, "orientation": [1,0,0,0], "x": )" + std::string(100, '[') +
                           std::string(100, ']') + "}]}";
  EXPECT_EQ(errorOf("deep", deep),
            "keyframes[0].x[0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]["
            "0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0][0]: JSON nested "
            "more than 64 levels deep");
}

TEST(JsonInput, StreamsOneArrayAndBoundsItsLength) {
  std::vector<std::string> seen;
  JsonStream stream;
  stream.key = "items";
  stream.maxElements = 3;
  stream.elementsName = "items";
  stream.onElement = [&](const Json& element, std::size_t i) { seen.push_back(std::to_string(i) + element.dump()); };
  const Json j =
      parseJson(R"({"a": [1, {"items": [5]}], "items": [1, [2, [3]], {"k": {"v": 4}}], "z": 0})", "f.json", &stream);
  EXPECT_EQ(seen, (std::vector<std::string>{"01", "1[2,[3]]", R"(2{"k":{"v":4}})"}));
  EXPECT_EQ(j.dump(), R"({"a":[1,{"items":[5]}],"items":[],"z":0})");  // nested "items" is not the stream
  seen.clear();
  try {
    parseJson(R"({"items": [1, 2, 3, 4]})", "f.json", &stream);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: items: has more than 3 items (the limit)");
  }
  EXPECT_EQ(seen.size(), 3u);  // the fourth was refused before it was read
  // Outside the stream, and in each element, at most kMaxJsonValuesPerPart values (the root and "x" count).
  std::string many = R"({"x": [0)";
  for (std::size_t i = 1; i < kMaxJsonValuesPerPart; ++i) many += ",0";
  try {
    parseJson(many + "]}", "f.json", &stream);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f.json: x[65534]: has more than 65536 JSON values (the limit)");
  }
  // Each part has its own count: 60000 values outside and in each element are fine.
  std::string zeros = "0";
  for (int i = 1; i < 60000; ++i) zeros += ",0";
  EXPECT_NO_THROW(
      parseJson(R"({"a": [)" + zeros + R"(], "items": [[)" + zeros + "], [" + zeros + "]]}", "f.json", &stream));
}

}  // namespace
}  // namespace quatview
