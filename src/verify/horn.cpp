#include "verify/horn.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace quatview {

namespace {

// Relative spread (rms distance from the centroid over rms distance from the origin) at or below
// which a point set counts as a single point: rounding in the centroid leaves ~1e-16 of spread.
constexpr double kCoincidentSpread = 1e-12;

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument("hornAbsoluteOrientation: " + why); }

bool isFinite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// x in %.3g (3 significant digits) for messages.
std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return std::string(buf);
}

}  // namespace

AbsoluteOrientation hornAbsoluteOrientation(const std::vector<PointPair>& pairs, bool estimateScale) {
  const std::size_t n = pairs.size();
  if (n < 3) {
    fail("need at least 3 point pairs to determine a rotation, got " + std::to_string(n));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!isFinite(pairs[i].object) || !isFinite(pairs[i].view)) {
      fail("pair " + std::to_string(i) + " has a non-finite (NaN or infinite) " +
           (isFinite(pairs[i].object) ? "view" : "object") + " coordinate");
    }
  }

  // Centroids (Horn): the best translation maps the object centroid onto the view one,
  // so the rotation is found from the centred coordinates a' = a - ā, b' = b - b̄.
  const double count = static_cast<double>(n);
  glm::dvec3 objectCentroid(0.0), viewCentroid(0.0);
  for (const PointPair& p : pairs) {
    objectCentroid += p.object;
    viewCentroid += p.view;
  }
  objectCentroid /= count;
  viewCentroid /= count;

  // M = Σ a' b'^T: S[r][c] = Σ a'_r b'_c (Horn's S_xy = Σ x'_a y'_b), plus Σ|a'|^2, Σ|b'|^2, Σ|a|^2, Σ|b|^2.
  double S[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double objectSpread2 = 0, viewSpread2 = 0, objectSize2 = 0, viewSize2 = 0;
  for (const PointPair& p : pairs) {
    const glm::dvec3 a = p.object - objectCentroid;
    const glm::dvec3 b = p.view - viewCentroid;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        S[r][c] += a[r] * b[c];
      }
    }
    objectSpread2 += glm::dot(a, a);
    viewSpread2 += glm::dot(b, b);
    objectSize2 += glm::dot(p.object, p.object);
    viewSize2 += glm::dot(p.view, p.view);
  }
  bool finite = std::isfinite(objectSize2) && std::isfinite(viewSize2);
  for (const auto& row : S) {
    for (const double e : row) finite = finite && std::isfinite(e);
  }
  if (!finite) {
    fail("coordinates too large: sums of squares overflow a double");
  }
  if (std::sqrt(objectSpread2) <= kCoincidentSpread * std::sqrt(objectSize2)) {
    fail("degenerate point set: all " + std::to_string(n) + " object points coincide, so no rotation is defined");
  }
  if (std::sqrt(viewSpread2) <= kCoincidentSpread * std::sqrt(viewSize2)) {
    fail("degenerate point set: all " + std::to_string(n) + " view points coincide, so no rotation is defined");
  }

  // Horn's N (the symmetric matrix whose quadratic form q^T N q is Σ b'_i · (q a'_i q*)), index 0 = w.
  const double Sxx = S[0][0], Sxy = S[0][1], Sxz = S[0][2];
  const double Syx = S[1][0], Syy = S[1][1], Syz = S[1][2];
  const double Szx = S[2][0], Szy = S[2][1], Szz = S[2][2];
  Eigen::Matrix4d N;
  N << Sxx + Syy + Szz, Syz - Szy, Szx - Sxz, Sxy - Syx, Syz - Szy, Sxx - Syy - Szz, Sxy + Syx, Szx + Sxz, Szx - Sxz,
      Sxy + Syx, -Sxx + Syy - Szz, Syz + Szy, Sxy - Syx, Szx + Sxz, Syz + Szy, -Sxx - Syy + Szz;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(N);
  if (solver.info() != Eigen::Success) {
    fail("the eigen decomposition of Horn's matrix N did not converge");
  }
  // Eigenvalues come sorted ascending: λ1 = the largest, λ2 the next. trace N = 0, so λ1 >= 0, and
  // λ1 = 0 only for N = 0 (no correlation at all between the two sets).
  const double lambda1 = solver.eigenvalues()(3);
  const double lambda2 = solver.eigenvalues()(2);
  const double conditioning = lambda1 > 0 ? (lambda1 - lambda2) / lambda1 : 0.0;
  if (!(conditioning >= kHornMinConditioning)) {
    fail(
        "degenerate point set: the points are (nearly) collinear, so the rotation about their line is "
        "not determined (the two largest eigenvalues of Horn's N are equal within (λ1 - λ2) / λ1 = " +
        number(conditioning) + " < " + number(kHornMinConditioning) + "; λ1 = " + number(lambda1) +
        ", λ2 = " + number(lambda2) + ")");
  }

  const Eigen::Vector4d v = solver.eigenvectors().col(3);
  glm::dquat q(v(0), v(1), v(2), v(3));
  q /= glm::length(q);
  // q and -q are the same rotation; return the one with w >= 0 (at w = 0 the first non-zero of
  // x, y, z positive, as toAxisAngle does), so equal inputs give equal components.
  const double lead = q.w != 0.0 ? q.w : (q.x != 0.0 ? q.x : (q.y != 0.0 ? q.y : q.z));
  if (lead < 0.0) {
    q = -q;
  }

  AbsoluteOrientation result;
  result.rotation = q;
  result.pairs = n;
  result.conditioning = conditioning;
  // Horn's symmetric scale, the ratio of the rms spreads, which (unlike the
  // asymmetric forms) gives 1/s when the roles of the two sets are swapped.
  result.scale = estimateScale ? std::sqrt(viewSpread2 / objectSpread2) : 1.0;
  const glm::dmat3 sR = result.scale * glm::mat3_cast(q);
  result.translation = viewCentroid - sR * objectCentroid;

  double residual2 = 0;
  for (const PointPair& p : pairs) {
    const glm::dvec3 e = sR * p.object + result.translation - p.view;
    residual2 += glm::dot(e, e);
  }
  result.rmsResidual = std::sqrt(residual2 / count);
  return result;
}

}  // namespace quatview
