#include "core/arcball.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/rotation.h"

namespace quatview {

namespace {

// Projections shorter than this are the axis pole: their direction is rounding noise.
constexpr double kPoleLength = 1e-6;

const std::array<glm::vec3, 3> kViewAxes = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};

glm::vec3 toFloat(const glm::dvec3& v) {
  return glm::vec3(static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z));
}

// Shoemake's NearestConstraintAxis over the view axes: the axis whose constrained point has the
// largest dot with `point`; strict '>' from -1, so ties go to the first (X, then Y).
glm::vec3 nearestViewAxis(const glm::vec3& point) {
  glm::vec3 best = kViewAxes[0];
  float max = -1.0f;
  for (const glm::vec3& axis : kViewAxes) {
    const float d = glm::dot(Arcball::constrainToAxis(point, axis), point);
    if (d > max) {
      max = d;
      best = axis;
    }
  }
  return best;
}

glm::vec3 axisFor(ArcballConstraint constraint, const glm::vec3& pressPoint) {
  switch (constraint) {
    case ArcballConstraint::X: return kViewAxes[0];
    case ArcballConstraint::Y: return kViewAxes[1];
    case ArcballConstraint::Z: return kViewAxes[2];
    case ArcballConstraint::Nearest: return nearestViewAxis(pressPoint);
    case ArcballConstraint::None: break;
  }
  return glm::vec3(0.0f);
}

}  // namespace

void Arcball::setViewport(int width, int height) {
  if (width <= 0 || height <= 0 || (width == width_ && height == height_)) {
    return;
  }
  if (dragging_) {
    // Re-base the drag where the cursor is: the orientation it has now becomes the start, and the
    // same cursor on the new ball becomes the press point, so the resize itself turns nothing.
    startOrientation_ = orientationAt(lastCursor_);
    width_ = width;
    height_ = height;
    startPoint_ = mapToSphere(lastCursor_);
    return;
  }
  width_ = width;
  height_ = height;
}

glm::vec3 Arcball::mapToSphere(glm::vec2 cursor) const {
  if (!std::isfinite(cursor.x) || !std::isfinite(cursor.y)) {
    return glm::vec3(0.0f, 0.0f, 1.0f);
  }
  // Double: huge cursors square without overflow, and x² + y² near 1 is decided without float noise.
  const double cx = 0.5 * width_;
  const double cy = 0.5 * height_;
  const double r = 0.5 * std::min(width_, height_);
  const double x = (static_cast<double>(cursor.x) - cx) / r;
  const double y = (cy - static_cast<double>(cursor.y)) / r;  // window y is down, the ball's y is up
  const double mag = x * x + y * y;
  if (mag > 1.0) {
    const double s = 1.0 / std::sqrt(mag);  // outside: the nearest rim point
    return toFloat(glm::dvec3(x * s, y * s, 0.0));
  }
  return toFloat(glm::dvec3(x, y, std::sqrt(1.0 - mag)));
}

void Arcball::beginDrag(glm::vec2 cursor, const glm::quat& orientation, ArcballConstraint constraint) {
  const std::optional<glm::quat> start = normalizedRotation(orientation);
  if (!start) {
    throw std::invalid_argument("Arcball::beginDrag: orientation is zero or not finite");
  }
  startOrientation_ = *start;
  startPoint_ = mapToSphere(cursor);
  axis_ = axisFor(constraint, startPoint_);
  lastCursor_ = cursor;
  dragging_ = true;
}

glm::quat Arcball::dragTo(glm::vec2 cursor) {
  if (dragging_) {
    lastCursor_ = cursor;
  }
  return orientationAt(cursor);
}

glm::quat Arcball::orientationAt(glm::vec2 cursor) const {
  if (!dragging_) {
    return restOrientation_;
  }
  const glm::quat drag = dragQuaternion(constrained(startPoint_), constrained(mapToSphere(cursor)));
  // Unit inputs make drag unit up to rounding; renormalising every time keeps |q| = 1 for ever.
  return normalizedRotation(drag * startOrientation_).value_or(startOrientation_);
}

void Arcball::endDrag() {
  if (dragging_) {
    restOrientation_ = orientationAt(lastCursor_);
  }
  dragging_ = false;
  axis_ = glm::vec3(0.0f);
}

bool Arcball::dragging() const { return dragging_; }

glm::vec3 Arcball::constraintAxis() const { return axis_; }

glm::quat Arcball::dragQuaternion(const glm::vec3& from, const glm::vec3& to) {
  // Shoemake's Qt_FromBallPoints: [from·to, from×to] = to * conj(from) as pure quaternions.
  // Double products: a float dot of two unit vectors can miss 1 by a few ulps more.
  const glm::dvec3 a(from);
  const glm::dvec3 b(to);
  const glm::dvec3 v = glm::cross(a, b);
  return glm::quat(static_cast<float>(glm::dot(a, b)), static_cast<float>(v.x), static_cast<float>(v.y),
                   static_cast<float>(v.z));
}

glm::vec3 Arcball::constrainToAxis(const glm::vec3& point, const glm::vec3& axis) {
  const glm::dvec3 p(point);
  const glm::dvec3 a(axis);
  glm::dvec3 onPlane = p - a * glm::dot(a, p);
  const double len = glm::length(onPlane);
  if (len > kPoleLength) {
    // Shoemake: keep the constrained point on the front half (z >= 0). For the view axes X and Y
    // onPlane.z is the point's own z (>= 0 on the ball), for Z it is 0, so this only acts for
    // axes tilted out of the screen plane.
    if (onPlane.z < 0.0) {
      onPlane = -onPlane;
    }
    return toFloat(onPlane / len);
  }
  // At the pole every point of the circle is as near: pick one deterministically (Shoemake's choice,
  // with ±Z both caught, where his `axis.z == 1` test would normalise a zero vector for -Z).
  const glm::dvec2 side(-a.y, a.x);
  const double sideLen = glm::length(side);
  if (sideLen < kPoleLength) {
    return glm::vec3(1.0f, 0.0f, 0.0f);
  }
  return toFloat(glm::dvec3(side / sideLen, 0.0));
}

glm::vec3 Arcball::constrained(const glm::vec3& spherePoint) const {
  if (axis_ == glm::vec3(0.0f)) {
    return spherePoint;
  }
  return constrainToAxis(spherePoint, axis_);
}

glm::quat arcballDragResult(const glm::quat& start, int width, int height, glm::vec2 press, glm::vec2 release,
                            ArcballConstraint constraint) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("arcballDragResult: viewport size must be positive");
  }
  Arcball ball;
  ball.setViewport(width, height);
  ball.beginDrag(press, start, constraint);
  return ball.dragTo(release);
}

}  // namespace quatview
