// Keyframe tracks: (time in seconds, unit quaternion) keys sampled by slerp or Shoemake's squad.
// GLM only (no JSON: the file form is app/keyframe_file.h).
//
// Sampling rules of KeyframeTrack::sample(time) (glTF 2.0 Appendix C where it has a rule):
//   - 0 keys: std::logic_error (there is nothing to sample). A non-finite time: std::invalid_argument.
//   - 1 key: that key, as stored, at every time.
//   - Loop off: before the first key time the first key, after the last key time the last key (clamped).
//   - Loop on: time wraps modulo duration() into the period [startTime(), endTime()), so sample is
//     periodic and endTime() itself gives the FIRST key; after the last key the path starts again at the
//     first key (a jump, unless the last key is the same rotation as the first: that makes a seamless loop).
//     Times already inside the period are not touched.
//   - At a key's exact time: the stored key as it is (bit for bit; no sign change, no renormalisation).
//   - Between keys t_i < time < t_{i+1}: u = (time - t_i) / (t_{i+1} - t_i), then
//       Slerp: slerpShortest(q_i, q_{i+1}, u): the shorter arc (q_{i+1} negated when dot < 0) at constant
//         angular velocity. Keys exactly 180° apart as rotations (dot = 0) have no unique shorter arc; the
//         choice is the positive sign (no negation), so the path is the great circle from q_i towards
//         q_{i+1} as given, and its midpoint is the 90° turn along that path. Keys q and -q are the
//         same rotation: negation makes them equal, and the segment is constant.
//       Squad: Shoemake's spherical cubic, for an angular velocity that is continuous through the keys.
//         The keys are first sign-aligned (each one negated when its dot with the previous aligned key is
//         negative, dot = 0 kept as above), a_i; control points
//           s_i = a_i exp(-(log(a_i^-1 a_{i+1}) + log(a_i^-1 a_{i-1})) / 4),
//         the end keys using themselves as their missing neighbour (a_{-1} = a_0, a_n = a_{n-1}), and
//           squad(u) = slerp(slerp(a_i, a_{i+1}, u), slerp(s_i, s_{i+1}, u), 2u(1 - u))
//         with slerps that do not flip signs (the alignment already did). The classic formula assumes
//         uniform key spacing: with non-uniform spacing the path's direction is still smooth through a
//         key, but the angular speed (per second) changes there by the ratio of the two intervals.
//         Looping does not change the end conditions (no segment joins the last key to the first).
//   Both compute in double and return a unit quaternion (normalised, then rounded to float); no NaN for
//   unit keys, including nearly equal, antipodal (q, -q) and 180°-apart keys.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatview {

// How a track interpolates between keys (see the rules above).
enum class Interpolation { Slerp, Squad };

// One key: time in seconds (finite), orientation a unit quaternion.
struct Keyframe {
  double time;
  glm::quat orientation;
};

// A key orientation whose norm is within this of 1 is stored exactly as given; any other non-zero
// finite one is normalised (q/|q|, in double).
inline constexpr double kKeyUnitNormTolerance = 1e-6;

// A keyframe track: keys sorted by strictly increasing time, an interpolation mode and a loop flag.
class KeyframeTrack {
 public:
  // An empty track (sample throws until a key is added).
  KeyframeTrack() = default;

  // Throws std::invalid_argument when a time is not finite or not strictly greater than the one
  // before, or an orientation is zero or not finite (not unit-normalisable). Orientations are kept
  // as given when unit within kKeyUnitNormTolerance, else normalised.
  explicit KeyframeTrack(std::vector<Keyframe> keys, Interpolation interpolation = Interpolation::Slerp,
                         bool loop = false);

  // Appends a key at `time` seconds (finite, > endTime() unless empty), same orientation rules and
  // exceptions (std::invalid_argument) as the constructor.
  void add(double time, const glm::quat& orientation);

  // Removes the last key; std::logic_error when the track is empty.
  void removeLast();

  // The keys, as stored (sorted, orientations unit).
  const std::vector<Keyframe>& keys() const;

  // True when there are no keys.
  bool empty() const;

  // Number of keys.
  std::size_t size() const;

  // First key time in seconds (0 for an empty track).
  double startTime() const;

  // Last key time in seconds (0 for an empty track).
  double endTime() const;

  // endTime() - startTime() in seconds, >= 0 (0 for 0 or 1 keys).
  double duration() const;

  // The interpolation between keys (default Slerp).
  Interpolation interpolation() const;

  // Selects the interpolation for this track.
  void setInterpolation(Interpolation interpolation);

  // True when sampling wraps time into [startTime(), endTime()) (default false: clamp).
  bool loops() const;

  // Turns looping on or off.
  void setLoop(bool loop);

  // The orientation at `time` seconds (unit); rules at the top of this file. Throws std::logic_error
  // for 0 keys, std::invalid_argument for a non-finite time.
  glm::quat sample(double time) const;

 private:
  // Checks and stores one key after the existing ones (no control-point update).
  void append(double time, const glm::quat& orientation, std::size_t index);
  // Recomputes the sign-aligned keys and squad control points (double) from keys_.
  void rebuildSquad();
  // Key i sign-aligned to the aligned key before it (aligned_[0..i-1] must be up to date).
  glm::dquat alignedKey(std::size_t i) const;
  // Recomputes control point i from aligned_[i-1..i+1].
  void updateControl(std::size_t i);

  std::vector<Keyframe> keys_;
  Interpolation interpolation_ = Interpolation::Slerp;
  bool loop_ = false;
  std::vector<glm::dquat> aligned_;   // keys_ sign-aligned, for squad
  std::vector<glm::dquat> controls_;  // Shoemake's s_i, for squad
};

// The plain shortest-arc slerp with the fallback, exposed for tests and reuse: a, b unit, t in [0, 1]
// (outside: extrapolates along the same great circle). b is negated when dot(a, b) < 0 (dot = 0: not),
// computed in double at constant angular velocity, normalised lerp when a and the (negated) b are
// nearly equal (4D angle below 1e-4 rad, where the two differ by under 1e-13 rad). t = 0 returns a and
// t = 1 returns the (possibly negated) b exactly; otherwise the result is unit.
glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t);

}  // namespace quatview
