#include "core/keyframes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/constants.hpp>

#include "core/number_text.h"
#include "core/rotation.h"

namespace quatview {

namespace {

// Below this 4D angle (radians) between two unit quaternions, slerp is replaced by a normalised lerp:
// the two differ by about θ³/40 (< 1e-13 rad here), and sin θ never reaches 0.
constexpr double kNlerpBelow = 1e-4;

glm::dquat toDouble(const glm::quat& q) { return glm::dquat(q.w, q.x, q.y, q.z); }

glm::quat toFloat(const glm::dquat& q) {
  return glm::quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
}

double dot4(const glm::dquat& a, const glm::dquat& b) { return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z; }

double norm4(const glm::dquat& q) { return std::sqrt(dot4(q, q)); }

// The angle between unit a and b as 4-vectors, in [0, π]: 2·atan2(|a - b|, |a + b|), accurate at both
// ends (acos of the dot is not).
double angle4(const glm::dquat& a, const glm::dquat& b) { return 2.0 * std::atan2(norm4(a - b), norm4(a + b)); }

// Slerp of unit a, b in double. shortest: b negated when dot < 0 (the rotation slerp); otherwise the
// great circle through a and b as given (squad's inner slerps, whose inputs are already aligned).
glm::dquat slerpDouble(const glm::dquat& a, glm::dquat b, double u, bool shortest) {
  if (shortest && dot4(a, b) < 0.0) {
    b = -b;
  }
  double theta = angle4(a, b);
  if (!shortest && glm::pi<double>() - theta < kNlerpBelow) {
    // Antipodal without the flip: no unique great circle; take the short one (they are one rotation).
    b = -b;
    theta = glm::pi<double>() - theta;
  }
  glm::dquat r;
  if (theta < kNlerpBelow) {
    r = a * (1.0 - u) + b * u;  // nearly equal: normalised lerp
  } else {
    const double s = std::sin(theta);
    r = a * (std::sin((1.0 - u) * theta) / s) + b * (std::sin(u * theta) / s);
  }
  return r / norm4(r);
}

// log of a unit quaternion [cos φ, sin φ·n] -> φ·n (φ in [0, π]), via atan2 so small φ stays accurate.
glm::dvec3 logUnit(const glm::dquat& q) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s == 0.0) {
    return glm::dvec3(0.0);  // ±1: the identity rotation (aligned inputs never give -1 here)
  }
  return v * (std::atan2(s, q.w) / s);
}

// exp of the pure quaternion [0, v] -> [cos |v|, sin |v|·v/|v|].
glm::dquat expPure(const glm::dvec3& v) {
  const double a = glm::length(v);
  if (a == 0.0) {
    return glm::dquat(1.0, 0.0, 0.0, 0.0);
  }
  const glm::dvec3 w = v * (std::sin(a) / a);
  return glm::dquat(std::cos(a), w.x, w.y, w.z);
}

std::string keyText(std::size_t index) { return "KeyframeTrack: key " + std::to_string(index) + ": "; }

}  // namespace

KeyframeTrack::KeyframeTrack(std::vector<Keyframe> keys, Interpolation interpolation, bool loop)
    : interpolation_(interpolation), loop_(loop) {
  keys_.reserve(keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    append(keys[i].time, keys[i].orientation, i);
  }
  rebuildSquad();
}

void KeyframeTrack::append(double time, const glm::quat& orientation, std::size_t index) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument(keyText(index) + "time is not finite");
  }
  if (!keys_.empty() && !(time > keys_.back().time)) {
    throw std::invalid_argument(keyText(index) + "time " + numberText(time) +
                                " is not greater than the previous key's time " + numberText(keys_.back().time));
  }
  const std::optional<glm::quat> unit = normalizedRotation(orientation);
  if (!unit) {
    throw std::invalid_argument(keyText(index) + "orientation is zero or not finite");
  }
  const double norm = glm::length(toDouble(orientation));
  keys_.push_back({time, std::abs(norm - 1.0) <= kKeyUnitNormTolerance ? orientation : *unit});
}

void KeyframeTrack::add(double time, const glm::quat& orientation) {
  append(time, orientation, keys_.size());
  // Only the new key's alignment and the last two control points depend on it: O(1) per key, so
  // adding n keys one by one (K in the viewer) is linear, not quadratic.
  const std::size_t n = keys_.size();
  aligned_.push_back(alignedKey(n - 1));
  controls_.resize(n);
  updateControl(n - 1);
  if (n >= 2) updateControl(n - 2);
}

void KeyframeTrack::removeLast() {
  if (keys_.empty()) {
    throw std::logic_error("KeyframeTrack::removeLast: the track is empty");
  }
  keys_.pop_back();
  aligned_.pop_back();
  controls_.pop_back();
  if (!keys_.empty()) updateControl(keys_.size() - 1);
}

glm::dquat KeyframeTrack::alignedKey(std::size_t i) const {
  const glm::dquat q = toDouble(keys_[i].orientation);
  const glm::dquat unit = q / norm4(q);  // stored keys may be off unit by kKeyUnitNormTolerance
  return (i > 0 && dot4(aligned_[i - 1], unit) < 0.0) ? -unit : unit;
}

void KeyframeTrack::updateControl(std::size_t i) {
  const std::size_t n = keys_.size();
  const glm::dquat& a = aligned_[i];
  const glm::dquat& prev = aligned_[i == 0 ? 0 : i - 1];
  const glm::dquat& next = aligned_[i + 1 < n ? i + 1 : i];
  const glm::dquat inv = glm::conjugate(a);
  const glm::dvec3 tangent = logUnit(inv * next) + logUnit(inv * prev);
  const glm::dquat s = a * expPure(tangent * -0.25);
  controls_[i] = s / norm4(s);
}

void KeyframeTrack::rebuildSquad() {
  const std::size_t n = keys_.size();
  aligned_.clear();
  aligned_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) aligned_.push_back(alignedKey(i));
  controls_.resize(n);
  for (std::size_t i = 0; i < n; ++i) updateControl(i);
}

const std::vector<Keyframe>& KeyframeTrack::keys() const { return keys_; }

bool KeyframeTrack::empty() const { return keys_.empty(); }

std::size_t KeyframeTrack::size() const { return keys_.size(); }

double KeyframeTrack::startTime() const { return keys_.empty() ? 0.0 : keys_.front().time; }

double KeyframeTrack::endTime() const { return keys_.empty() ? 0.0 : keys_.back().time; }

double KeyframeTrack::duration() const { return endTime() - startTime(); }

Interpolation KeyframeTrack::interpolation() const { return interpolation_; }

void KeyframeTrack::setInterpolation(Interpolation interpolation) { interpolation_ = interpolation; }

bool KeyframeTrack::loops() const { return loop_; }

void KeyframeTrack::setLoop(bool loop) { loop_ = loop; }

glm::quat KeyframeTrack::sample(double time) const {
  if (keys_.empty()) {
    throw std::logic_error("KeyframeTrack::sample: the track has no keys");
  }
  if (!std::isfinite(time)) {
    throw std::invalid_argument("KeyframeTrack::sample: time is not finite");
  }
  if (keys_.size() == 1) {
    return keys_.front().orientation;
  }
  const double start = keys_.front().time;
  const double end = keys_.back().time;
  if (loop_ && (time < start || time >= end)) {
    const double period = end - start;
    double offset = std::fmod(time - start, period);  // exact, in (-period, period)
    if (offset < 0.0) {
      offset += period;
    }
    time = start + offset;
    if (!(time < end)) {
      time = start;  // rounding reached the end: the period is [start, end)
    }
  }
  if (time <= start) {
    return keys_.front().orientation;
  }
  if (time >= end) {
    return keys_.back().orientation;
  }
  // First key later than `time`; the segment is [i, i + 1] with keys_[i].time <= time.
  const auto later =
      std::upper_bound(keys_.begin(), keys_.end(), time, [](double t, const Keyframe& key) { return t < key.time; });
  const std::size_t i = static_cast<std::size_t>(later - keys_.begin()) - 1;
  if (keys_[i].time == time) {
    return keys_[i].orientation;
  }
  const double u = (time - keys_[i].time) / (keys_[i + 1].time - keys_[i].time);
  if (interpolation_ == Interpolation::Squad) {
    const glm::dquat path = slerpDouble(aligned_[i], aligned_[i + 1], u, false);
    const glm::dquat control = slerpDouble(controls_[i], controls_[i + 1], u, false);
    return toFloat(slerpDouble(path, control, 2.0 * u * (1.0 - u), false));
  }
  const glm::dquat a = toDouble(keys_[i].orientation);
  const glm::dquat b = toDouble(keys_[i + 1].orientation);
  return toFloat(slerpDouble(a / norm4(a), b / norm4(b), u, true));
}

glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t) {
  const bool flip = dot4(toDouble(a), toDouble(b)) < 0.0;
  if (t == 0.0f) {
    return a;
  }
  if (t == 1.0f) {
    return flip ? -b : b;
  }
  return toFloat(slerpDouble(toDouble(a), toDouble(b), static_cast<double>(t), true));
}

}  // namespace quatview
