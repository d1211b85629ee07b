// Horn's absolute orientation (J. Opt. Soc. Am. A 4(4), 1987): worked examples with hand-checked
// numbers, then random rotations (fixed seeds) without and with noise, the q / -q convention, planar
// point sets and the degenerate inputs that must throw. Rotations are compared as rotations
// (angleBetween / |dot|), never component by component.
#include "verify/horn.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "core/rotation.h"

namespace quatview {
namespace {

const double kPi = glm::pi<double>();
const double kHalfSqrt2 = std::sqrt(0.5);
const glm::dvec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// The rotation tolerance of the noise-free tests, radians.
constexpr double kExact = 1e-9;

glm::quat toFloat(const glm::dquat& q) {
  return glm::quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
}

// angleBetween (core/rotation.h) in double: 2·atan2(|v|, |w|) of conj(a)·b, in [0, π], 0 for b = -a.
// The core helper takes float quaternions, whose rounding alone is ~1e-7 rad, too coarse to check
// 1e-9; the float helper is cross-checked against this one below.
double angleBetweenD(const glm::dquat& a, const glm::dquat& b) {
  const glm::dquat r = glm::conjugate(a) * b;
  return 2.0 * std::atan2(glm::length(glm::dvec3(r.x, r.y, r.z)), std::abs(r.w));
}

glm::dquat axisAngle(const glm::dvec3& axis, double radians) {
  const glm::dvec3 u = glm::normalize(axis);
  const double s = std::sin(0.5 * radians);
  return glm::dquat(std::cos(0.5 * radians), s * u.x, s * u.y, s * u.z);
}

double degrees(double radians) { return radians * 180.0 / kPi; }

// Runs f, expects std::invalid_argument whose message contains every one of `words` (printed if `print`).
template <typename F>
void expectInvalid(F f, const std::vector<std::string>& words, bool print = true) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (print) std::printf("    invalid_argument: %s\n", what.c_str());
    for (const std::string& w : words) {
      EXPECT_NE(what.find(w), std::string::npos) << "'" << w << "' not in: " << what;
    }
  }
}

// Every draw is its own statement: the order in which function arguments are evaluated is
// unspecified (GCC and Clang differ), and the tests must see the same numbers with either.
class Random {
 public:
  explicit Random(unsigned long long seed) : gen_(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  double gauss(double sigma) { return std::normal_distribution<double>(0.0, sigma)(gen_); }
  glm::dvec3 gauss3(double sigma) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = gauss(sigma);
    return v;
  }
  glm::dvec3 box(double h) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = uniform(-h, h);
    return v;
  }
  glm::dvec3 logUniform3(double lo, double hi) {
    glm::dvec3 v;
    for (int i = 0; i < 3; ++i) v[i] = logUniform(lo, hi);
    return v;
  }
  glm::dvec3 unitVector() { return glm::normalize(gauss3(1.0)); }
  // Uniform on SO(3): a normalised 4D Gaussian.
  glm::dquat rotation() {
    const double w = gauss(1);
    const double x = gauss(1);
    const double y = gauss(1);
    const double z = gauss(1);
    const glm::dquat q(w, x, y, z);
    return q / glm::length(q);
  }
  std::size_t count(std::size_t lo, std::size_t hi) {
    return static_cast<std::size_t>(std::llround(logUniform(static_cast<double>(lo), static_cast<double>(hi))));
  }

 private:
  std::mt19937_64 gen_;
};

// A cloud of n points in a box with random (anisotropic) extents, turned and moved off the origin.
std::vector<glm::dvec3> randomCloud(Random& rnd, std::size_t n) {
  const glm::dvec3 extent = rnd.logUniform3(0.1, 10);
  const glm::dquat tilt = rnd.rotation();
  const glm::dvec3 centre = rnd.box(50);
  std::vector<glm::dvec3> cloud(n);
  for (glm::dvec3& p : cloud) {
    p = centre + tilt * (extent * rnd.box(1));
  }
  return cloud;
}

// b_i = s R a_i + t (+ Gaussian noise of standard deviation sigma per coordinate).
std::vector<PointPair> transform(const std::vector<glm::dvec3>& cloud, const glm::dquat& q, double s,
                                 const glm::dvec3& t, Random* noise = nullptr, double sigma = 0) {
  const glm::dmat3 sR = s * glm::mat3_cast(q);
  std::vector<PointPair> pairs;
  pairs.reserve(cloud.size());
  for (const glm::dvec3& a : cloud) {
    glm::dvec3 b = sR * a + t;
    if (noise != nullptr) b += noise->gauss3(sigma);
    pairs.push_back({a, b});
  }
  return pairs;
}

// ---------------------------------------------------------------------------------------------------
// Worked examples.

// 90° about z, the images of a = i, j, k: b = j, -i, k. By hand: ā = (1,1,1)/3, b̄ = (-1,1,1)/3,
// M = Σ a b^T - 3 ā b̄^T = [[1/3, 2/3, -1/3], [-2/3, -1/3, -1/3], [1/3, -1/3, 2/3]], so
//   N = [[ 2/3, 0,  2/3,  4/3],
//        [ 0,   0,  0,    0  ],
//        [ 2/3, 0, -4/3, -2/3],
//        [ 4/3, 0, -2/3,  2/3]],
// N (1,0,0,1) = 2 (1,0,0,1): q = (1,0,0,1)/√2 = [cos 45°, sin 45° k]; eigenvalues 2, 0, 0, -2 (the
// centred points span a plane: C = Σ a'a'^T has eigenvalues 1, 1, 0 and λ(N) = ±c1±c2±c3), so the
// conditioning (λ1 - λ2)/λ1 is exactly 1.
TEST(HornWorkedExample, NinetyDegreesAboutZFromTheImagesOfIJK) {
  const std::vector<PointPair> pairs = {{kX, kY}, {kY, -kX}, {kZ, kZ}};
  const AbsoluteOrientation r = hornAbsoluteOrientation(pairs);
  const glm::dquat expected(kHalfSqrt2, 0, 0, kHalfSqrt2);
  EXPECT_LT(angleBetweenD(r.rotation, expected), 1e-15);
  EXPECT_NEAR(std::abs(glm::dot(r.rotation, expected)), 1.0, 1e-15);
  EXPECT_GE(r.rotation.w, 0.0);
  // The core's float helpers agree: same rotation as --axis-angle 0,0,1,90, axis z, angle π/2.
  const glm::quat f = toFloat(r.rotation);
  EXPECT_TRUE(sameRotation(f, rotationFromAxisAngle(glm::vec3(0, 0, 1), glm::half_pi<float>()), 1e-6f));
  const AxisAngle aa = toAxisAngle(f);
  EXPECT_NEAR(aa.radians, glm::half_pi<float>(), 1e-6f);
  EXPECT_NEAR(aa.axis.z, 1.0f, 1e-6f);
  EXPECT_NEAR(r.conditioning, 1.0, 1e-14);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_LT(glm::length(r.translation), 1e-15);
  EXPECT_LT(r.rmsResidual, 1e-15);
  EXPECT_EQ(r.pairs, 3u);
  // It takes object directions to view directions: R i = j.
  EXPECT_LT(glm::length(r.rotation * kX - kY), 1e-15);

  // Scaled by 2 and moved by (1, 2, 3): b = 2 R a + t. M doubles, N's eigenvalues become 4, 0, 0, -4
  // (same q, same conditioning), s = sqrt(Σ|b'|^2 / Σ|a'|^2) = sqrt(4) = 2, t = b̄ - 2 R ā = (1, 2, 3).
  const glm::dvec3 t(1, 2, 3);
  const std::vector<PointPair> moved = {{kX, 2.0 * kY + t}, {kY, -2.0 * kX + t}, {kZ, 2.0 * kZ + t}};
  const AbsoluteOrientation m = hornAbsoluteOrientation(moved, true);
  EXPECT_LT(angleBetweenD(m.rotation, expected), 1e-15);
  EXPECT_NEAR(m.scale, 2.0, 1e-15);
  EXPECT_LT(glm::length(m.translation - t), 1e-14);
  EXPECT_NEAR(m.conditioning, 1.0, 1e-14);
  EXPECT_LT(m.rmsResidual, 1e-14);

  // Without estimating the scale the rotation is the same (Horn: R does not depend on s), s = 1,
  // t = b̄ - R ā = (2 R ā + t) - R ā = t + R ā = t + (-1, 1, 1)/3, and each residual is
  // R a + t' - b = -R a', of length |a'| = sqrt(4/9 + 1/9 + 1/9) = sqrt(2/3).
  const AbsoluteOrientation u = hornAbsoluteOrientation(moved, false);
  EXPECT_LT(angleBetweenD(u.rotation, expected), 1e-15);
  EXPECT_EQ(u.scale, 1.0);
  EXPECT_LT(glm::length(u.translation - (t + glm::dvec3(-1, 1, 1) / 3.0)), 1e-14);
  EXPECT_NEAR(u.rmsResidual, std::sqrt(2.0 / 3.0), 1e-14);
}

// The oblique example of docs/QUATERNIONS.md section 3: q = [√2/2, (i + k)/2] (90° about (i + k)/√2)
// takes 2i to i + √2 j + k. The images of 2i, 2j, 2k (j ⊥ axis: 2j -> √2 (k - i); 2k -> i - √2 j + k)
// and the origin give back that q.
TEST(HornWorkedExample, SeedEquation35) {
  const double r2 = std::sqrt(2.0);
  const std::vector<PointPair> pairs = {{glm::dvec3(0), glm::dvec3(0)},
                                        {2.0 * kX, glm::dvec3(1, r2, 1)},
                                        {2.0 * kY, glm::dvec3(-r2, 0, r2)},
                                        {2.0 * kZ, glm::dvec3(1, -r2, 1)}};
  const AbsoluteOrientation r = hornAbsoluteOrientation(pairs);
  const glm::dquat expected(kHalfSqrt2, 0.5, 0, 0.5);
  EXPECT_LT(angleBetweenD(r.rotation, expected), 1e-15);
  EXPECT_LT(r.rmsResidual, 1e-15);
  EXPECT_LT(glm::length(r.translation), 1e-15);
  EXPECT_TRUE(sameRotation(toFloat(r.rotation), glm::quat(0.70710678f, 0.5f, 0.0f, 0.5f), 1e-6f));
}

// ---------------------------------------------------------------------------------------------------
// Random rotations, no noise.

struct Case {
  std::string kind;
  glm::dquat q;
};

std::vector<Case> rotationCases(Random& rnd) {
  std::vector<Case> cases;
  cases.reserve(80 + 1 + 50 + 50 + 6 + 20);
  for (int i = 0; i < 80; ++i) cases.push_back({"uniform", rnd.rotation()});
  cases.push_back({"identity", glm::dquat(1, 0, 0, 0)});
  for (int i = 0; i < 50; ++i) {
    const glm::dvec3 axis = rnd.unitVector();
    cases.push_back({"near identity", axisAngle(axis, rnd.logUniform(1e-12, 1e-3))});
  }
  for (int i = 0; i < 50; ++i) {
    const glm::dvec3 axis = rnd.unitVector();
    cases.push_back({"near 180", axisAngle(axis, kPi - rnd.logUniform(1e-12, 1e-3))});
  }
  // Exactly 180° (w = 0 exactly), about the axes and about random axes, in both signs.
  for (const glm::dvec3& axis : {kX, kY, kZ, -kX, -kY, -kZ}) {
    cases.push_back({"exactly 180 about an axis", glm::dquat(0, axis.x, axis.y, axis.z)});
  }
  for (int i = 0; i < 20; ++i) {
    const glm::dvec3 a = rnd.unitVector();
    cases.push_back({"exactly 180", glm::dquat(0, a.x, a.y, a.z)});
  }
  return cases;
}

TEST(HornRandom, RecoversRotationScaleAndTranslationWithoutNoise) {
  Random rnd(20240501);
  const std::vector<Case> cases = rotationCases(rnd);
  ASSERT_GE(cases.size(), 200u);
  double worstAngle = 0, worstAngleNoScale = 0, worstScale = 0, worstTranslation = 0, worstResidual = 0;
  std::string worstKind;
  std::size_t minPoints = std::numeric_limits<std::size_t>::max(), maxPoints = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const std::size_t n = i == 0 ? 10 : (i == 1 ? 10000 : rnd.count(10, 10000));
    minPoints = std::min(minPoints, n);
    maxPoints = std::max(maxPoints, n);
    const double s = rnd.logUniform(0.01, 100);
    const glm::dvec3 t = rnd.box(100);
    const std::vector<glm::dvec3> cloud = randomCloud(rnd, n);
    const std::vector<PointPair> pairs = transform(cloud, c.q, s, t);
    SCOPED_TRACE(c.kind + " case " + std::to_string(i) + ", " + std::to_string(n) +
                 " points, s = " + std::to_string(s));

    const AbsoluteOrientation r = hornAbsoluteOrientation(pairs, true);
    const double angle = angleBetweenD(r.rotation, c.q);
    EXPECT_LT(angle, kExact);
    EXPECT_NEAR(glm::length(r.rotation), 1.0, 1e-15);
    EXPECT_NEAR(std::abs(glm::dot(r.rotation, c.q)), 1.0, 1e-15);
    EXPECT_EQ(r.pairs, n);
    EXPECT_GT(r.conditioning, 0.0);
    EXPECT_LE(r.conditioning, 4.0 / 3.0 + 1e-12);  // trace N = 0, so λ2 >= -λ1/3
    const double scaleError = std::abs(r.scale - s) / s;
    EXPECT_LT(scaleError, 1e-12);
    // t is in view units, whose size here is |t| + s |centre|: relative 1e-12 of that.
    double size = 0;
    for (const PointPair& p : pairs) size = std::max(size, glm::length(p.view));
    const double translationError = glm::length(r.translation - t) / size;
    EXPECT_LT(translationError, 1e-12);
    const double residual = r.rmsResidual / size;
    EXPECT_LT(residual, 1e-13);

    // Not estimating s: the same rotation, s = 1 (the residual is then the scale misfit).
    const AbsoluteOrientation u = hornAbsoluteOrientation(pairs, false);
    EXPECT_EQ(u.scale, 1.0);
    const double angleNoScale = angleBetweenD(u.rotation, c.q);
    EXPECT_LT(angleNoScale, kExact);

    if (angle > worstAngle) {
      worstAngle = angle;
      worstKind = c.kind + " (" + std::to_string(n) + " points)";
    }
    worstAngleNoScale = std::max(worstAngleNoScale, angleNoScale);
    worstScale = std::max(worstScale, scaleError);
    worstTranslation = std::max(worstTranslation, translationError);
    worstResidual = std::max(worstResidual, residual);
  }
  std::printf(
      "    %zu rotations, %zu..%zu points: largest angle error %.3g rad (%s), %.3g rad without "
      "scale;\n    largest relative errors: scale %.3g, translation %.3g, rms residual %.3g\n",
      cases.size(), minPoints, maxPoints, worstAngle, worstKind.c_str(), worstAngleNoScale, worstScale,
      worstTranslation, worstResidual);
  RecordProperty("largest_angle_error_rad", std::to_string(worstAngle));
}

// Horn's symmetry: swapping the roles of the sets gives the inverse rotation and, with the symmetric
// scale, exactly 1/s.
TEST(HornRandom, SwappingTheSetsGivesTheInverse) {
  Random rnd(7);
  for (int i = 0; i < 20; ++i) {
    const glm::dquat q = rnd.rotation();
    const double s = rnd.logUniform(0.1, 10);
    const std::vector<glm::dvec3> cloud = randomCloud(rnd, 50);
    const glm::dvec3 t = rnd.box(10);
    std::vector<PointPair> pairs = transform(cloud, q, s, t, &rnd, 1e-2);
    const AbsoluteOrientation forward = hornAbsoluteOrientation(pairs, true);
    for (PointPair& p : pairs) std::swap(p.object, p.view);
    const AbsoluteOrientation backward = hornAbsoluteOrientation(pairs, true);
    EXPECT_LT(angleBetweenD(backward.rotation, glm::conjugate(forward.rotation)), 1e-12);
    EXPECT_NEAR(backward.scale * forward.scale, 1.0, 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------------
// The sign of q.

TEST(HornSign, QAndMinusQGiveTheSameUnitResult) {
  Random rnd(99);
  for (int i = 0; i < 50; ++i) {
    glm::dquat q = rnd.rotation();
    if (i == 0) q = glm::dquat(0, 0, 1, 0);  // exactly 180°, w = 0
    const std::vector<glm::dvec3> cloud = randomCloud(rnd, 30);
    const glm::dvec3 t = rnd.box(5);
    const AbsoluteOrientation plus = hornAbsoluteOrientation(transform(cloud, q, 1, t));
    const AbsoluteOrientation minus = hornAbsoluteOrientation(transform(cloud, -q, 1, t));
    // -q builds the same points (to rounding), so the same rotation; both are unit and close to
    // either sign of the truth.
    EXPECT_LT(angleBetweenD(plus.rotation, minus.rotation), 1e-12);
    EXPECT_LT(angleBetweenD(plus.rotation, q), kExact);
    EXPECT_LT(angleBetweenD(plus.rotation, -q), kExact);
    EXPECT_NEAR(std::abs(glm::dot(plus.rotation, q)), 1.0, 1e-15);
    EXPECT_NEAR(std::abs(glm::dot(minus.rotation, -q)), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(plus.rotation), 1.0, 1e-15);
    EXPECT_NEAR(glm::length(minus.rotation), 1.0, 1e-15);
    // The returned sign is canonical: w >= 0, so equal inputs give equal components.
    EXPECT_GE(plus.rotation.w, 0.0);
    EXPECT_GE(minus.rotation.w, 0.0);
    // And the core's float comparison says the same.
    EXPECT_TRUE(sameRotation(toFloat(plus.rotation), toFloat(-q), 1e-6f));
  }
}

// ---------------------------------------------------------------------------------------------------
// Noise: with isotropic noise σ on b, the first-order rotation error δθ (a 3-vector, |δθ| = the angle)
// has covariance σ² (tr(C) I - C)^-1, C = s² Σ a'a'^T, so the rms error is σ sqrt(tr((tr(C) I - C)^-1))
// ~ σ/√n: for a cube [-1, 1]^3 (C ≈ n/3 I) it is σ sqrt(9 / (2n)) ≈ 2.1 σ/√n.

struct NoiseRun {
  double rms = 0, max = 0, predicted = 0, scaleError = 0;
};

NoiseRun noiseRun(Random& rnd, std::size_t n, double sigma, int trials) {
  NoiseRun run;
  double sum2 = 0, predicted2 = 0;
  for (int k = 0; k < trials; ++k) {
    const glm::dquat q = rnd.rotation();
    const double s = rnd.uniform(0.5, 2);
    std::vector<glm::dvec3> cloud(n);
    for (glm::dvec3& p : cloud) p = rnd.box(1);
    const AbsoluteOrientation r = hornAbsoluteOrientation(transform(cloud, q, s, rnd.box(10), &rnd, sigma), true);
    const double e = angleBetweenD(r.rotation, q);
    sum2 += e * e;
    run.max = std::max(run.max, e);
    run.scaleError = std::max(run.scaleError, std::abs(r.scale - s) / s);

    glm::dvec3 mean(0.0);
    for (const glm::dvec3& p : cloud) mean += p;
    mean /= static_cast<double>(n);
    glm::dmat3 C(0.0);
    for (const glm::dvec3& p : cloud) C += glm::outerProduct(p - mean, p - mean);
    C *= s * s;
    const glm::dmat3 info = (C[0][0] + C[1][1] + C[2][2]) * glm::dmat3(1.0) - C;
    const glm::dmat3 cov = glm::inverse(info);
    predicted2 += sigma * sigma * (cov[0][0] + cov[1][1] + cov[2][2]);
  }
  run.rms = std::sqrt(sum2 / trials);
  run.predicted = std::sqrt(predicted2 / trials);
  return run;
}

TEST(HornNoise, ErrorShrinksLikeSigmaOverRootN) {
  Random rnd(31337);
  constexpr int kTrials = 40;
  std::printf("    %6s %8s %13s %13s %13s %9s %9s\n", "n", "sigma", "rms err (deg)", "max err (deg)", "predicted",
              "rms/pred", "rms*√n/σ");
  double rmsAt100 = 0, rmsAt10000 = 0, maxAt10000 = 0;
  for (const std::size_t n : {std::size_t{10}, std::size_t{100}, std::size_t{1000}, std::size_t{10000}}) {
    const double sigma = 1e-3;
    const NoiseRun run = noiseRun(rnd, n, sigma, kTrials);
    const double ratio = run.rms / run.predicted;
    std::printf("    %6zu %8.0e %13.3g %13.3g %13.3g %9.3f %9.3f\n", n, sigma, degrees(run.rms), degrees(run.max),
                degrees(run.predicted), ratio, run.rms * std::sqrt(static_cast<double>(n)) / sigma);
    // 40 trials x 3 components: the measured rms has a standard deviation of ~6.5% about its
    // expectation (400 trials give 1.00 +- 0.02 at every n), so the bounds are ~4.5 sd; 10 points
    // are too few for the first-order formula to hold as tightly.
    EXPECT_GT(ratio, n == 10 ? 0.6 : 0.7) << n;
    EXPECT_LT(ratio, n == 10 ? 1.5 : 1.35) << n;
    if (n == 100) rmsAt100 = run.rms;
    if (n == 10000) {
      rmsAt10000 = run.rms;
      maxAt10000 = run.max;
      EXPECT_LT(run.scaleError, 1e-4);
    }
  }
  // 100x the points, 1/10 the error.
  EXPECT_GT(rmsAt100 / rmsAt10000, 7.0);
  EXPECT_LT(rmsAt100 / rmsAt10000, 14.0);
  // 10 000 points, σ = 1e-3 (0.05% of the cloud's size): well under 0.01°.
  EXPECT_LT(degrees(maxAt10000), 0.01);
  RecordProperty("max_error_deg_n10000_sigma1e-3", std::to_string(degrees(maxAt10000)));
}

TEST(HornNoise, ErrorGrowsLinearlyWithSigmaAndResidualMeasuresIt) {
  Random rnd(4242);
  constexpr std::size_t kN = 1000;
  double previous = 0;
  for (const double sigma : {1e-6, 1e-4, 1e-2}) {
    const NoiseRun run = noiseRun(rnd, kN, sigma, 20);
    std::printf("    n = %zu, sigma = %.0e: rms error %.3g deg, max %.3g deg, predicted %.3g deg\n", kN, sigma,
                degrees(run.rms), degrees(run.max), degrees(run.predicted));
    EXPECT_GT(run.rms / run.predicted, 0.7);
    EXPECT_LT(run.rms / run.predicted, 1.4);
    if (previous > 0) {
      EXPECT_GT(run.rms / previous, 50.0);  // σ x100
      EXPECT_LT(run.rms / previous, 200.0);
    }
    previous = run.rms;
  }
  // The rms residual estimates the noise: E|e|^2 ≈ 3σ² (n - 7/3) / n for 7 fitted parameters over 3n
  // coordinates.
  const double sigma = 1e-3;
  std::vector<glm::dvec3> cloud(kN);
  for (glm::dvec3& p : cloud) p = rnd.box(1);
  const AbsoluteOrientation r =
      hornAbsoluteOrientation(transform(cloud, rnd.rotation(), 1.5, glm::dvec3(1, 2, 3), &rnd, sigma), true);
  EXPECT_NEAR(r.rmsResidual / (sigma * std::sqrt(3.0)), 1.0, 0.05);
  EXPECT_LT(glm::length(r.translation - glm::dvec3(1, 2, 3)), 10 * sigma);
  EXPECT_NEAR(r.conditioning, 4.0 / 3.0, 0.2);  // a cube: C ≈ c I, λ(N) ≈ 3c, -c, -c, -c
}

// ---------------------------------------------------------------------------------------------------
// Planar and nearly degenerate point sets.

TEST(HornPlanar, PointsOnAPlaneStillDetermineTheRotation) {
  Random rnd(5);
  double worst = 0;
  for (int i = 0; i < 40; ++i) {
    const glm::dquat q = i < 3 ? glm::dquat(0, i == 0, i == 1, i == 2) : rnd.rotation();
    std::vector<glm::dvec3> cloud;
    if (i % 4 == 0) {
      // The minimum: 3 points, a random triangle.
      cloud = {rnd.box(1), rnd.box(1), rnd.box(1)};
    } else {
      // z = 0, or (odd i) a tilted plane off the origin.
      const glm::dquat tilt = i % 2 ? rnd.rotation() : glm::dquat(1, 0, 0, 0);
      const glm::dvec3 offset = i % 2 ? rnd.box(10) : glm::dvec3(0.0);
      for (int k = 0; k < 100; ++k) {
        glm::dvec3 p = rnd.box(1);
        p.z = 0;
        cloud.push_back(offset + tilt * p);
      }
    }
    const AbsoluteOrientation r = hornAbsoluteOrientation(transform(cloud, q, 2, rnd.box(3)), true);
    const double e = angleBetweenD(r.rotation, q);
    EXPECT_LT(e, kExact) << i;
    EXPECT_NEAR(r.scale, 2.0, 1e-12);
    EXPECT_LT(r.rmsResidual, 1e-12);
    worst = std::max(worst, e);
  }
  std::printf("    planar sets: largest angle error %.3g rad\n", worst);
}

TEST(HornPlanar, ThinButNotCollinearStillWorks) {
  Random rnd(6);
  for (const double width : {1e-2, 1e-3}) {
    const glm::dquat q = rnd.rotation();
    std::vector<glm::dvec3> cloud;
    cloud.reserve(200);
    for (int k = 0; k < 200; ++k) {
      cloud.push_back(rnd.box(1) * glm::dvec3(1, width, width));
    }
    const AbsoluteOrientation r = hornAbsoluteOrientation(transform(cloud, q, 1, glm::dvec3(0.0)));
    // The error grows like rounding / conditioning (~width² here).
    std::printf("    line of width %.0e: conditioning %.3g, angle error %.3g rad\n", width, r.conditioning,
                angleBetweenD(r.rotation, q));
    EXPECT_LT(angleBetweenD(r.rotation, q), kExact);
    EXPECT_LT(r.conditioning, 10 * width * width);
  }
}

// ---------------------------------------------------------------------------------------------------
// Inputs that must throw.

TEST(HornErrors, FewerThanThreePairs) {
  const glm::dquat q(kHalfSqrt2, 0, 0, kHalfSqrt2);
  for (std::size_t n = 0; n < 3; ++n) {
    std::vector<glm::dvec3> points = {kX, kY, kZ};
    points.resize(n);
    expectInvalid([&] { hornAbsoluteOrientation(transform(points, q, 1, glm::dvec3(0.0))); },
                  {"at least 3", "got " + std::to_string(n)});
  }
}

TEST(HornErrors, NonFinitePoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<PointPair> good = {{kX, kY}, {kY, -kX}, {kZ, kZ}, {glm::dvec3(1), glm::dvec3(-1, 1, 1)}};
  {
    std::vector<PointPair> p = good;
    p[2].object.y = nan;
    expectInvalid([&] { hornAbsoluteOrientation(p); }, {"pair 2", "non-finite", "object"});
  }
  {
    std::vector<PointPair> p = good;
    p[3].view.z = inf;
    expectInvalid([&] { hornAbsoluteOrientation(p, true); }, {"pair 3", "non-finite", "view"});
  }
  {
    std::vector<PointPair> p = good;
    p[0].view.x = -inf;
    p[0].object.x = nan;
    expectInvalid([&] { hornAbsoluteOrientation(p); }, {"pair 0", "non-finite"});
  }
  {
    // Finite but so large that the sums of squares overflow.
    std::vector<PointPair> p = good;
    for (PointPair& pp : p) pp.object *= 1e200;
    expectInvalid([&] { hornAbsoluteOrientation(p); }, {"too large"});
  }
}

TEST(HornErrors, CoincidentPoints) {
  const glm::dvec3 p(0.1, 0.2, 0.3);
  const std::vector<PointPair> objectSame = {{p, kX}, {p, kY}, {p, kZ}, {p, glm::dvec3(1)}};
  expectInvalid([&] { hornAbsoluteOrientation(objectSame); }, {"degenerate", "object points coincide"});
  const std::vector<PointPair> viewSame = {{kX, p}, {kY, p}, {kZ, p}};
  expectInvalid([&] { hornAbsoluteOrientation(viewSame, true); }, {"degenerate", "view points coincide"});
  const std::vector<PointPair> allZero(5, PointPair{glm::dvec3(0.0), glm::dvec3(0.0)});
  expectInvalid([&] { hornAbsoluteOrientation(allZero); }, {"degenerate", "coincide"});
}

TEST(HornErrors, CollinearPoints) {
  Random rnd(8);
  for (int i = 0; i < 20; ++i) {
    const glm::dvec3 origin = rnd.box(10), direction = rnd.unitVector();
    std::vector<glm::dvec3> line;
    line.reserve(50);
    for (int k = 0; k < (i == 0 ? 3 : 50); ++k) line.push_back(origin + rnd.uniform(-5, 5) * direction);
    if (i == 1) {
      // Off the line by 1e-6 of its length: conditioning ~1e-13, still degenerate.
      for (glm::dvec3& p : line) p += 1e-6 * rnd.box(1);
    }
    const glm::dquat q = rnd.rotation();
    expectInvalid([&] { hornAbsoluteOrientation(transform(line, q, 1.5, rnd.box(10)), i % 2 == 0); },
                  {"degenerate", "collinear"}, i < 2);
  }
}

}  // namespace
}  // namespace quatview
