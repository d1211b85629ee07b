// Absolute orientation from point pairs: Berthold K. P. Horn, "Closed-form solution of absolute
// orientation using unit quaternions", J. Opt. Soc. Am. A 4(4), 629-642, 1987.
//
// Given pairs (object-space point a_i, view-space point b_i) with b_i ≈ s R a_i + t, the rotation
// minimising Σ |s R a_i + t - b_i|^2 is the unit quaternion q that is the eigenvector of Horn's
// symmetric 4x4 matrix N (built from M = Σ a'_i b'_i^T of the centred points) with the largest
// eigenvalue. Everything is done in double; the rotation is returned as glm::dquat(w, x, y, z), to be
// compared as a rotation (q and -q are the same), never component by component.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatview {

// One correspondence: the same physical point in both frames, in any consistent length unit.
struct PointPair {
  glm::dvec3 object;  // a_i: position in object (model) space
  glm::dvec3 view;    // b_i: position in view space, ≈ s R a_i + t
};

// The similarity b ≈ s R a + t that best fits the pairs (least squares), and how well it does.
struct AbsoluteOrientation {
  glm::dquat rotation{1, 0, 0, 0};  // unit, takes object-space directions to view space (w >= 0)
  double scale = 1;                 // s, dimensionless view/object length ratio (1 when not estimated)
  glm::dvec3 translation{0.0};      // t, in view-space units: b̄ - s R ā
  double rmsResidual = 0;           // sqrt(mean |s R a + t - b|^2), in the points' units
  std::size_t pairs = 0;            // number of pairs used
  double conditioning = 0;  // (λ1 - λ2) / λ1 of N, in [0, 4/3] (trace N = 0): near 0 the rotation is ill-determined
                            // (e.g. all points on a line)
};

// Conditioning below this means the point set is degenerate (collinear or coincident): throw.
inline constexpr double kHornMinConditioning = 1e-9;

// Horn's closed form. estimateScale = true also fits s with Horn's symmetric formula
// s = sqrt(Σ|b'|^2 / Σ|a'|^2) (the rotation does not depend on s either way).
// Throws std::invalid_argument for fewer than 3 pairs, non-finite points, or coincident/collinear point
// sets (degenerate: conditioning < kHornMinConditioning); the message says which and why.
AbsoluteOrientation hornAbsoluteOrientation(const std::vector<PointPair>& pairs, bool estimateScale = false);

}  // namespace quatview
