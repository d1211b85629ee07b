// Arcball tests: Shoemake's ARCBALL (GI '92) (docs/ARCHITECTURE.md). Rotations are compared
// as rotations (angleBetween / sameRotation, i.e. |dot|), never component by component, except where
// the quaternion itself is the point (q = -1 for a 360° turn). Random inputs use fixed seeds.
#include "core/arcball.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "core/rotation.h"

namespace quatview {
namespace {

constexpr float kTol = 1e-6f;
const float kPi = glm::pi<float>();
const glm::quat kIdentity(1, 0, 0, 0);
const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// An 800x600 window: centre (400, 300), ball radius 300.
constexpr int kW = 800, kH = 600;
const glm::vec2 kCentre(400, 300);
constexpr float kR = 300;

// Window coordinates of the ball point at (x, y) in ball units (y up), e.g. (1, 0) = right rim.
glm::vec2 cursorAt(float x, float y) { return kCentre + glm::vec2(x * kR, -y * kR); }

Arcball makeBall(int w = kW, int h = kH) {
  Arcball ball;
  ball.setViewport(w, h);
  return ball;
}

void expectVecNear(const glm::vec3& actual, const glm::vec3& expected, float tol = kTol) {
  EXPECT_NEAR(actual.x, expected.x, tol);
  EXPECT_NEAR(actual.y, expected.y, tol);
  EXPECT_NEAR(actual.z, expected.z, tol);
}

bool isFinite(const glm::quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

// The drag part of an orientation: result = drag * start, so drag = result * start^-1.
glm::quat dragPart(const glm::quat& result, const glm::quat& start) { return result * glm::inverse(start); }

// Unsigned angle between two vectors, via atan2 so it is accurate at 0 and π.
float vectorAngle(const glm::vec3& a, const glm::vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

struct Random {
  std::mt19937 rng;
  explicit Random(unsigned seed) : rng(seed) {}
  float uniform(float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); }
  // Uniform on the whole unit sphere (normal samples, normalised).
  glm::vec3 unitVector() {
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (;;) {
      const glm::vec3 v(n(rng), n(rng), n(rng));
      const float len = glm::length(v);
      if (len > 0.1f) return v / len;
    }
  }
  glm::quat unitQuat() {
    std::normal_distribution<float> n(0.0f, 1.0f);
    for (;;) {
      const glm::quat q(n(rng), n(rng), n(rng), n(rng));
      const float len = glm::length(q);
      if (len > 0.1f) return q / len;
    }
  }
  // A cursor anywhere in the window or up to half a window beyond it (so also outside the ball).
  glm::vec2 cursor(int w = kW, int h = kH) {
    return glm::vec2(uniform(-0.5f * static_cast<float>(w), 1.5f * static_cast<float>(w)),
                     uniform(-0.5f * static_cast<float>(h), 1.5f * static_cast<float>(h)));
  }
};

const ArcballConstraint kAllConstraints[] = {ArcballConstraint::None, ArcballConstraint::X, ArcballConstraint::Y,
                                             ArcballConstraint::Z, ArcballConstraint::Nearest};

// ---- Cursor -> sphere ----

TEST(MapToSphere, CentreIsTheFrontPoint) {
  expectVecNear(makeBall().mapToSphere(kCentre), kZ, 0.0f);
  expectVecNear(makeBall(601, 401).mapToSphere(glm::vec2(300.5f, 200.5f)), kZ, 0.0f);
}

TEST(MapToSphere, YIsUpXIsRightZTowardsTheViewer) {
  const Arcball ball = makeBall();
  EXPECT_GT(ball.mapToSphere(kCentre + glm::vec2(0, -10)).y, 0.0f);  // above the centre: window y smaller
  EXPECT_LT(ball.mapToSphere(kCentre + glm::vec2(0, 10)).y, 0.0f);
  EXPECT_GT(ball.mapToSphere(kCentre + glm::vec2(10, 0)).x, 0.0f);
  const float h = std::sqrt(0.5f);
  expectVecNear(ball.mapToSphere(kCentre + glm::vec2(150, -150)), glm::vec3(0.5f, 0.5f, h));
  expectVecNear(ball.mapToSphere(kCentre + glm::vec2(-150, 150)), glm::vec3(-0.5f, -0.5f, h));
}

TEST(MapToSphere, NonSquareViewportsUseTheSmallerSide) {
  // 800x600 and 600x800 both have radius 300; the rim is 300 px from the centre along either axis.
  for (const glm::ivec2 size : {glm::ivec2(800, 600), glm::ivec2(600, 800)}) {
    const Arcball ball = makeBall(size.x, size.y);
    const glm::vec2 c(0.5f * static_cast<float>(size.x), 0.5f * static_cast<float>(size.y));
    expectVecNear(ball.mapToSphere(c + glm::vec2(300, 0)), kX);
    expectVecNear(ball.mapToSphere(c + glm::vec2(0, -300)), kY);
    expectVecNear(ball.mapToSphere(c + glm::vec2(-150, 0)), glm::vec3(-0.5f, 0, std::sqrt(0.75f)));
    expectVecNear(ball.mapToSphere(c + glm::vec2(0, 150)), glm::vec3(0, -0.5f, std::sqrt(0.75f)));
    // Past the short side's rim but inside the window: already on the rim.
    expectVecNear(ball.mapToSphere(c + glm::vec2(0.0f, 350.0f)), -kY);
    expectVecNear(ball.mapToSphere(c + glm::vec2(350.0f, 0.0f)), kX);
  }
}

TEST(MapToSphere, UnitLengthInsideOnAndFarOutsideTheRim) {
  const Arcball ball = makeBall();
  Random random(101);
  for (int n = 0; n < 2000; ++n) {
    const glm::vec2 c = random.cursor();
    const glm::vec3 p = ball.mapToSphere(c);
    EXPECT_NEAR(glm::length(p), 1.0f, kTol);
    EXPECT_GE(p.z, 0.0f);
    if (glm::length(c - kCentre) > kR * 1.0001f) {
      EXPECT_EQ(p.z, 0.0f);
    }
  }
  for (int n = 0; n < 360; ++n) {  // exactly on the rim
    const float a = glm::radians(static_cast<float>(n));
    const glm::vec3 p = ball.mapToSphere(cursorAt(std::cos(a), std::sin(a)));
    EXPECT_NEAR(glm::length(p), 1.0f, kTol);
    EXPECT_NEAR(p.z, 0.0f, 1e-3f);  // sqrt of rounding noise at most
  }
  // Far outside: the nearest rim point, in the cursor's direction, never NaN or zero.
  const float h = std::sqrt(0.5f);
  for (const float far : {1e4f, 1e8f, 1e30f, 3e38f}) {
    expectVecNear(ball.mapToSphere(kCentre + glm::vec2(far, -far)), glm::vec3(h, h, 0));
    expectVecNear(ball.mapToSphere(glm::vec2(-far, 300)), -kX);
  }
}

TEST(MapToSphere, ContinuousAcrossTheRim) {
  // Inside at radius 1-e the height is sqrt(2e - e²): continuous (though steep) at the rim, so the
  // gap between a point just inside and one just outside shrinks to zero with e.
  const Arcball ball = makeBall();
  for (const double e : {1e-2, 1e-4, 1e-6}) {
    // 1.2: the float cursor (ulp ~6e-5 px at 700 px) moves the radius by up to ~2e-7.
    const float bound = static_cast<float>(1.2 * std::sqrt(2.0 * e) + 2.0 * e + 1e-6);
    for (int n = 0; n < 72; ++n) {
      const double a = 2.0 * 3.14159265358979323846 * n / 72.0;
      auto at = [&](double radius) {
        return glm::vec2(static_cast<float>(400.0 + 300.0 * radius * std::cos(a)),
                         static_cast<float>(300.0 - 300.0 * radius * std::sin(a)));
      };
      const glm::vec3 inside = ball.mapToSphere(at(1.0 - e));
      const glm::vec3 outside = ball.mapToSphere(at(1.0 + e));
      EXPECT_LT(glm::length(inside - outside), bound) << "e=" << e << " angle " << a;
      EXPECT_GT(inside.z, 0.0f);
      EXPECT_EQ(outside.z, 0.0f);
    }
  }
}

TEST(MapToSphere, NonFiniteCursorMapsToTheCentre) {
  const Arcball ball = makeBall();
  const float nan = std::nanf("");
  const float inf = INFINITY;
  for (const glm::vec2 c : {glm::vec2(nan, 10), glm::vec2(10, nan), glm::vec2(inf, 0), glm::vec2(0, -inf)}) {
    expectVecNear(ball.mapToSphere(c), kZ, 0.0f);
  }
}

// ---- The drag quaternion ----

TEST(DragQuaternion, ZeroDragIsTheIdentityNeverNaN) {
  Random random(202);
  for (int n = 0; n < 200; ++n) {
    const glm::vec3 p = random.unitVector();
    const glm::quat q = Arcball::dragQuaternion(p, p);
    EXPECT_NEAR(q.w, 1.0f, kTol);
    EXPECT_EQ(angleBetween(q, kIdentity), 0.0f);  // p × p is exactly zero
  }
  // Through the whole arcball: at the centre, inside, on the rim and outside.
  for (const glm::vec2 c : {kCentre, cursorAt(0.3f, -0.4f), cursorAt(1, 0), cursorAt(0, -1), glm::vec2(-500, 2000)}) {
    const glm::quat start = random.unitQuat();
    const glm::quat r = arcballDragResult(start, kW, kH, c, c);
    ASSERT_TRUE(isFinite(r));
    EXPECT_TRUE(sameRotation(r, start, kTol));
    EXPECT_NEAR(glm::length(r), 1.0f, kTol);
  }
}

TEST(DragQuaternion, IsUnitAndTurnsByTwiceTheArc) {
  Random random(303);
  for (int n = 0; n < 500; ++n) {
    const glm::vec3 a = random.unitVector();
    const glm::vec3 b = random.unitVector();
    const glm::quat q = Arcball::dragQuaternion(a, b);
    EXPECT_NEAR(glm::length(q), 1.0f, kTol);
    EXPECT_NEAR(toAxisAngle(q).radians, std::min(2 * vectorAngle(a, b), 2 * kPi - 2 * vectorAngle(a, b)), 1e-5f);
    // Turning a by twice the arc to b, in their plane, lands on a's mirror image through b.
    expectVecNear(rotateBySandwich(q, a), 2.0f * glm::dot(a, b) * b - a, 2e-6f);
    // It is b * conj(a) with a and b as pure quaternions (Hamilton products, GLM's operator*).
    const glm::quat product = pureQuaternion(b) * glm::conjugate(pureQuaternion(a));
    EXPECT_TRUE(sameRotation(q, product, kTol));
    EXPECT_GT(glm::dot(q, product), 0.0f);  // the same quaternion, not merely the same rotation
  }
}

TEST(DragQuaternion, ComposesExactlyForAnyThreePoints) {
  // q(a,b) = b a*, so q(b,c) q(a,b) = c b* b a* = c a* = q(a,c): for ANY a, b, c (b* b = |b|² = 1),
  // not only for points on one great circle, and with the plus sign.
  Random random(404);
  for (int n = 0; n < 1000; ++n) {
    const glm::vec3 a = random.unitVector();
    const glm::vec3 b = random.unitVector();
    const glm::vec3 c = random.unitVector();
    const glm::quat composed = Arcball::dragQuaternion(b, c) * Arcball::dragQuaternion(a, b);
    const glm::quat direct = Arcball::dragQuaternion(a, c);
    EXPECT_TRUE(sameRotation(composed, direct, 1e-5f)) << angleBetween(composed, direct);
    EXPECT_GT(glm::dot(composed, direct), 0.999f);
  }
}

TEST(DragQuaternion, OppositePointsGiveMinusOneAFullTurn) {
  const glm::quat q = Arcball::dragQuaternion(-kX, kX);
  EXPECT_EQ(q.w, -1.0f);
  EXPECT_EQ(q.x, 0.0f);
  EXPECT_EQ(q.y, 0.0f);
  EXPECT_EQ(q.z, 0.0f);
  Random random(505);
  for (int n = 0; n < 100; ++n) {
    const glm::vec3 p = random.unitVector();
    const glm::quat r = Arcball::dragQuaternion(p, -p);
    ASSERT_TRUE(isFinite(r));
    EXPECT_NEAR(r.w, -1.0f, kTol);
    EXPECT_TRUE(sameRotation(r, kIdentity, kTol));  // 360°: the identity as a rotation
  }
}

// ---- Whole drags ----

TEST(Drag, DraggingRightTurnsTheFrontTowardsPlusX) {
  const glm::quat r = arcballDragResult(kIdentity, kW, kH, kCentre, kCentre + glm::vec2(100, 0));
  const glm::vec3 front = rotateBySandwich(r, kZ);
  EXPECT_GT(front.x, 0.1f);
  EXPECT_NEAR(front.y, 0.0f, kTol);
  const AxisAngle aa = toAxisAngle(r);
  expectVecNear(aa.axis, kY);                                    // about +Y by a positive angle
  EXPECT_NEAR(aa.radians, 2.0f * std::asin(1.0f / 3.0f), kTol);  // twice the arc to (1/3, 0, √(8/9))
}

TEST(Drag, DraggingUpTurnsTheFrontTowardsPlusY) {
  const glm::quat r = arcballDragResult(kIdentity, kW, kH, kCentre, kCentre + glm::vec2(0, -100));
  const glm::vec3 front = rotateBySandwich(r, kZ);
  EXPECT_GT(front.y, 0.1f);
  EXPECT_NEAR(front.x, 0.0f, kTol);
  const AxisAngle aa = toAxisAngle(r);
  expectVecNear(aa.axis, -kX);
  EXPECT_NEAR(aa.radians, 2.0f * std::asin(1.0f / 3.0f), kTol);
}

TEST(Drag, TheDragTurnsInViewSpaceOnTopOfTheStart) {
  // orientation = q_drag * q_start: the drag acts after (to the left of) the start orientation.
  const glm::quat start = rotationFromAxisAngle(glm::vec3(1, 2, 3), 1.1f);
  const glm::vec2 press = cursorAt(-0.2f, 0.1f), release = cursorAt(0.5f, 0.4f);
  const Arcball ball = makeBall();
  const glm::quat drag = Arcball::dragQuaternion(ball.mapToSphere(press), ball.mapToSphere(release));
  EXPECT_TRUE(sameRotation(arcballDragResult(start, kW, kH, press, release), drag * start, kTol));
}

TEST(Drag, CentreToRimIsAHalfTurn) {
  // The rim itself: exactly (axis-aligned, exact floats) or just beyond it, since a float cursor a
  // rounding error inside the rim already has z ~ sqrt(2·1e-8) ~ 1e-4 (the sphere is steep there).
  for (int n = 0; n < 36; ++n) {
    const float a = glm::radians(10.0f * static_cast<float>(n));
    const float reach = n % 9 == 0 ? 1.0f : 1.0001f;
    const glm::vec2 rim = n % 9 == 0 ? cursorAt(std::round(std::cos(a)), std::round(std::sin(a)))
                                     : cursorAt(reach * std::cos(a), reach * std::sin(a));
    const glm::quat r = arcballDragResult(kIdentity, kW, kH, kCentre, rim);
    EXPECT_NEAR(angleBetween(r, kIdentity), kPi, 1e-5f);
    // About the in-screen axis perpendicular to the drag: z × (cos a, sin a, 0) = (-sin a, cos a, 0).
    EXPECT_NEAR(std::abs(glm::dot(toAxisAngle(r).axis, glm::vec3(-std::sin(a), std::cos(a), 0))), 1.0f, kTol);
  }
  const glm::quat right = arcballDragResult(kIdentity, kW, kH, kCentre, cursorAt(1, 0));
  expectVecNear(rotateBySandwich(right, kZ), -kZ);  // the front now faces away
}

TEST(Drag, RimThroughCentreToOppositeRimIsAFullTurn) {
  Random random(606);
  const glm::quat start = random.unitQuat();
  Arcball ball = makeBall();
  ball.beginDrag(cursorAt(-1, 0), start);
  EXPECT_NEAR(angleBetween(ball.dragTo(kCentre), start), kPi, 1e-5f);  // halfway: 180°
  const glm::quat end = ball.dragTo(cursorAt(1, 0));
  ASSERT_TRUE(isFinite(end));
  EXPECT_NEAR(glm::dot(end, start), -1.0f, kTol);  // q_drag = [-1, 0]: 360°, -start
  EXPECT_TRUE(sameRotation(end, start, kTol));     // the same rotation as the start
  for (int n = 0; n < 50; ++n) {                   // any diameter, pressed on the rim or beyond it
    const float a = random.uniform(0.0f, 2.0f * kPi);
    const float reach = random.uniform(1.0f, 3.0f);
    const glm::vec2 d(std::cos(a), std::sin(a));
    const glm::quat r = arcballDragResult(start, kW, kH, cursorAt(reach * d.x, reach * d.y), cursorAt(-d.x, -d.y));
    ASSERT_TRUE(isFinite(r));
    EXPECT_NEAR(glm::dot(r, start), -1.0f, 1e-5f);
  }
}

TEST(Drag, CirclingOutsideTheBallTurnsAboutTheViewAxisByTwiceTheSweep) {
  Random random(707);
  const glm::quat start = random.unitQuat();
  const float a0 = 0.7f;
  Arcball ball = makeBall();
  ball.beginDrag(cursorAt(1.5f * std::cos(a0), 1.5f * std::sin(a0)), start);
  for (int step = 1; step <= 170; ++step) {  // counter-clockwise on screen, up to 170°
    const float sweep = glm::radians(static_cast<float>(step));
    const float reach = 1.3f + 0.25f * std::sin(0.3f * static_cast<float>(step));  // outside, any distance
    const glm::quat r = ball.dragTo(cursorAt(reach * std::cos(a0 + sweep), reach * std::sin(a0 + sweep)));
    const glm::quat expected = rotationFromAxisAngle(kZ, 2.0f * sweep);
    EXPECT_TRUE(sameRotation(dragPart(r, start), expected, 1e-5f))
        << "sweep " << step << " degrees, off by " << angleBetween(dragPart(r, start), expected);
  }
}

TEST(Drag, ClosedPolylineReturnsToTheStart) {
  Random random(808);
  for (const ArcballConstraint constraint : kAllConstraints) {
    for (int trial = 0; trial < 10; ++trial) {
      const glm::quat start = random.unitQuat();
      const glm::vec2 press = random.cursor();
      Arcball ball = makeBall();
      ball.beginDrag(press, start, constraint);
      for (int n = 0; n < 200; ++n) {
        const glm::vec2 c = random.cursor();
        const glm::quat r = ball.dragTo(c);
        EXPECT_NEAR(glm::length(r), 1.0f, kTol);
        // Path independence: the orientation depends only on the press and the current point.
        EXPECT_EQ(angleBetween(r, arcballDragResult(start, kW, kH, press, c, constraint)), 0.0f);
      }
      const glm::quat back = ball.dragTo(press);
      EXPECT_TRUE(sameRotation(back, start, kTol)) << angleBetween(back, start);
      ball.endDrag();
      EXPECT_TRUE(sameRotation(ball.dragTo(random.cursor()), start, kTol));  // idle: where it ended
    }
  }
}

TEST(Drag, RevisitingAPointGivesTheSameOrientation) {
  Random random(909);
  const glm::quat start = random.unitQuat();
  Arcball ball = makeBall();
  ball.beginDrag(cursorAt(0.1f, 0.2f), start);
  const glm::vec2 probe = cursorAt(-0.6f, 0.3f);
  const glm::quat first = ball.dragTo(probe);
  for (int n = 0; n < 100; ++n) ball.dragTo(random.cursor());
  EXPECT_EQ(angleBetween(ball.dragTo(probe), first), 0.0f);
}

TEST(Drag, MillionAccumulatedDragsStayUnit) {
  Random random(1001);
  Arcball ball = makeBall();
  glm::quat q = kIdentity;
  float worst = 0.0f;
  for (int n = 0; n < 1000000; ++n) {
    ball.beginDrag(random.cursor(), q, n % 7 == 0 ? ArcballConstraint::Nearest : ArcballConstraint::None);
    q = ball.dragTo(random.cursor());
    ball.endDrag();
    worst = std::max(worst, std::abs(glm::length(q) - 1.0f));
  }
  ASSERT_TRUE(isFinite(q));
  EXPECT_LE(worst, kTol);
}

// ---- Constraints ----

TEST(Constraint, TheAxisStaysFixed) {
  Random random(1101);
  for (const ArcballConstraint constraint :
       {ArcballConstraint::X, ArcballConstraint::Y, ArcballConstraint::Z, ArcballConstraint::Nearest}) {
    for (int n = 0; n < 300; ++n) {
      const glm::quat start = random.unitQuat();
      Arcball ball = makeBall();
      ball.beginDrag(random.cursor(), start, constraint);
      const glm::vec3 axis = ball.constraintAxis();
      ASSERT_NEAR(glm::length(axis), 1.0f, 0.0f);
      if (constraint == ArcballConstraint::X) expectVecNear(axis, kX, 0.0f);
      if (constraint == ArcballConstraint::Y) expectVecNear(axis, kY, 0.0f);
      if (constraint == ArcballConstraint::Z) expectVecNear(axis, kZ, 0.0f);
      const glm::quat drag = dragPart(ball.dragTo(random.cursor()), start);
      expectVecNear(rotateBySandwich(drag, axis), axis, 2e-6f);  // the axis is not moved
      const AxisAngle aa = toAxisAngle(drag);
      if (aa.radians > 1e-3f) {
        EXPECT_NEAR(std::abs(glm::dot(aa.axis, axis)), 1.0f, 1e-5f);  // turned about ±axis
      }
    }
  }
}

TEST(Constraint, TurnsByTwiceTheArcBetweenTheConstrainedPoints) {
  // About Y from the centre to (0.5, 0.5, √½): constrained to (0.5, 0, √½)/|..|, an arc of
  // atan2(0.5, √½), so the turn is twice that, about +Y (dragging right).
  const float arc = std::atan2(0.5f, std::sqrt(0.5f));
  const glm::quat r = arcballDragResult(kIdentity, kW, kH, kCentre, cursorAt(0.5f, 0.5f), ArcballConstraint::Y);
  EXPECT_TRUE(sameRotation(r, rotationFromAxisAngle(kY, 2.0f * arc), kTol));
  // About Z, inside the ball: the points go to the rim circle; 90° around it is a 180° turn.
  const glm::quat z = arcballDragResult(kIdentity, kW, kH, cursorAt(0.3f, 0), cursorAt(0, 0.2f), ArcballConstraint::Z);
  EXPECT_TRUE(sameRotation(z, rotationFromAxisAngle(kZ, kPi), kTol));
}

TEST(Constraint, NearestPicksTheAxisWhoseCircleIsClosestAtDragStart) {
  auto nearestFor = [](glm::vec2 press) {
    Arcball ball = makeBall();
    ball.beginDrag(press, kIdentity, ArcballConstraint::Nearest);
    return ball.constraintAxis();
  };
  expectVecNear(nearestFor(cursorAt(0.05f, 0.8f)), kX, 0.0f);    // near the vertical: tilt about X
  expectVecNear(nearestFor(cursorAt(-0.8f, 0.05f)), kY, 0.0f);   // near the horizontal: about Y
  expectVecNear(nearestFor(cursorAt(0.68f, -0.68f)), kZ, 0.0f);  // near the rim: about Z
  expectVecNear(nearestFor(cursorAt(3.0f, 2.0f)), kZ, 0.0f);     // outside: on Z's circle
  expectVecNear(nearestFor(kCentre), kX, 0.0f);                  // X and Y tie: the first wins
  // Chosen once: moving afterwards does not switch the axis.
  Arcball ball = makeBall();
  ball.beginDrag(cursorAt(0.05f, 0.8f), kIdentity, ArcballConstraint::Nearest);
  ball.dragTo(cursorAt(2.0f, 0.1f));
  expectVecNear(ball.constraintAxis(), kX, 0.0f);
}

TEST(Constraint, AxisIsZeroWhenUnconstrainedOrIdle) {
  Arcball ball = makeBall();
  expectVecNear(ball.constraintAxis(), glm::vec3(0), 0.0f);
  ball.beginDrag(kCentre, kIdentity);
  expectVecNear(ball.constraintAxis(), glm::vec3(0), 0.0f);
  ball.beginDrag(kCentre, kIdentity, ArcballConstraint::Y);  // a restart replaces the drag
  expectVecNear(ball.constraintAxis(), kY, 0.0f);
  ball.endDrag();
  expectVecNear(ball.constraintAxis(), glm::vec3(0), 0.0f);
}

TEST(ConstrainToAxis, ProjectsOntoTheGreatCirclePerpendicularToTheAxis) {
  Random random(1201);
  for (int n = 0; n < 1000; ++n) {
    const glm::vec3 p = random.unitVector();
    const glm::vec3 a = random.unitVector();
    const glm::vec3 c = Arcball::constrainToAxis(p, a);
    EXPECT_NEAR(glm::length(c), 1.0f, kTol);
    EXPECT_NEAR(glm::dot(c, a), 0.0f, 2e-6f);
    EXPECT_GE(c.z, 0.0f);
    // Parallel to the projection p - (p·a)a (same or opposite direction, by the hemisphere rule).
    const glm::vec3 proj = p - glm::dot(p, a) * a;
    if (glm::length(proj) > 1e-3f) {
      EXPECT_LT(glm::length(glm::cross(c, glm::normalize(proj))), 1e-5f);
    }
  }
  const float h = std::sqrt(0.5f);
  expectVecNear(Arcball::constrainToAxis(glm::vec3(0.6f, 0.0f, 0.8f), kY), glm::vec3(0.6f, 0, 0.8f));
  expectVecNear(Arcball::constrainToAxis(glm::vec3(0.6f, 0.8f, 0.0f), kX), kY);
  expectVecNear(Arcball::constrainToAxis(glm::vec3(0.0f, h, h), kZ), kY);
}

TEST(ConstrainToAxis, NegatesAProjectionBehindTheScreen) {
  // Shoemake's hemisphere rule: a = (0, 1, 1)/√2, p = +Y projects to (0, ½, -½); its z < 0, so the
  // constrained point is the opposite one, (0, -√½, √½), on the front half.
  const float h = std::sqrt(0.5f);
  expectVecNear(Arcball::constrainToAxis(kY, glm::vec3(0, h, h)), glm::vec3(0, -h, h));
  expectVecNear(Arcball::constrainToAxis(-kY, glm::vec3(0, h, h)), glm::vec3(0, -h, h));
  // Not for the screen-plane axes on the ball's front: z of the projection is the point's own z.
  expectVecNear(Arcball::constrainToAxis(glm::vec3(0.6f, 0.0f, 0.8f), kX), glm::vec3(0, 0, 1));
}

TEST(ConstrainToAxis, AtTheAxisPolePicksAFixedPerpendicularPoint) {
  expectVecNear(Arcball::constrainToAxis(kZ, kZ), kX, 0.0f);    // the centre, about Z
  expectVecNear(Arcball::constrainToAxis(-kZ, -kZ), kX, 0.0f);  // -Z too (no zero-vector normalise)
  expectVecNear(Arcball::constrainToAxis(kX, kX), kY, 0.0f);    // (-a.y, a.x, 0)
  expectVecNear(Arcball::constrainToAxis(-kX, kX), kY, 0.0f);
  expectVecNear(Arcball::constrainToAxis(kY, kY), -kX, 0.0f);
  // A drag about X pressed exactly at the pole (rim, level with the centre) is still finite.
  const glm::quat r = arcballDragResult(kIdentity, kW, kH, cursorAt(1, 0), cursorAt(0, 0.5f), ArcballConstraint::X);
  ASSERT_TRUE(isFinite(r));
  EXPECT_NEAR(std::abs(toAxisAngle(r).axis.x), 1.0f, kTol);
}

// ---- Resizing ----

TEST(Resize, BetweenDragsChangesTheBallNotTheOrientation) {
  Arcball ball = makeBall();
  ball.beginDrag(kCentre, kIdentity);
  ball.dragTo(cursorAt(0.4f, 0.1f));
  ball.endDrag();
  const glm::quat ended = ball.dragTo(kCentre);  // idle: the orientation the drag ended at
  ball.setViewport(1600, 1200);                  // centre (800, 600), radius 600
  EXPECT_EQ(angleBetween(ball.dragTo(kCentre), ended), 0.0f);
  // The new ball is in use: the old right rim (700, 300) is now inside, and (1400, 600) is the rim.
  expectVecNear(ball.mapToSphere(glm::vec2(800, 600)), kZ, 0.0f);
  expectVecNear(ball.mapToSphere(glm::vec2(1400, 600)), kX);
  EXPECT_GT(ball.mapToSphere(glm::vec2(700, 300)).z, 0.1f);
  ball.beginDrag(glm::vec2(800, 600), ended);
  EXPECT_NEAR(angleBetween(ball.dragTo(glm::vec2(1400, 600)), ended), kPi, 1e-5f);
}

TEST(Resize, MidDragKeepsTheOrientationAndUsesTheNewBall) {
  Random random(1301);
  for (const ArcballConstraint constraint : kAllConstraints) {
    for (int n = 0; n < 50; ++n) {
      const glm::quat start = random.unitQuat();
      Arcball ball = makeBall();
      ball.beginDrag(random.cursor(), start, constraint);
      const glm::vec2 c1 = random.cursor();
      const glm::quat before = ball.dragTo(c1);
      const glm::vec3 axis = ball.constraintAxis();
      const int w = static_cast<int>(random.uniform(100, 2000));
      const int h = static_cast<int>(random.uniform(100, 2000));
      ball.setViewport(w, h);
      EXPECT_TRUE(sameRotation(ball.dragTo(c1), before, kTol));  // the resize turns nothing
      expectVecNear(ball.constraintAxis(), axis, 0.0f);
      // From here on the drag is the new ball's drag from c1, from the orientation at the resize.
      // Nearest stays the axis chosen at the press (a fresh drag from c1 could choose another).
      const ArcballConstraint resolved = axis == kX   ? ArcballConstraint::X
                                         : axis == kY ? ArcballConstraint::Y
                                         : axis == kZ ? ArcballConstraint::Z
                                                      : ArcballConstraint::None;
      const glm::vec2 c2 = random.cursor(w, h);
      const glm::quat after = ball.dragTo(c2);
      const glm::quat expected = arcballDragResult(before, w, h, c1, c2, resolved);
      EXPECT_TRUE(sameRotation(after, expected, kTol)) << angleBetween(after, expected);
      const glm::quat last = ball.dragTo(c2);
      ball.endDrag();
      EXPECT_TRUE(sameRotation(ball.dragTo(c1), last, 0.0f));
    }
  }
}

TEST(Resize, NonPositiveSizesAreIgnored) {
  Arcball ball = makeBall();
  ball.setViewport(0, 0);  // a minimised window
  ball.setViewport(-5, 100);
  expectVecNear(ball.mapToSphere(cursorAt(1, 0)), kX);
  EXPECT_THROW(arcballDragResult(kIdentity, 0, 600, kCentre, kCentre), std::invalid_argument);
  EXPECT_THROW(arcballDragResult(kIdentity, 800, -1, kCentre, kCentre), std::invalid_argument);
}

// ---- State and the replay helper ----

TEST(State, DraggingFlagAndIdleOrientation) {
  Arcball ball = makeBall();
  EXPECT_FALSE(ball.dragging());
  EXPECT_EQ(angleBetween(ball.dragTo(cursorAt(0.5f, 0.5f)), kIdentity), 0.0f);  // before any drag
  const glm::quat start = rotationFromAxisAngle(kX, 0.5f);
  ball.beginDrag(kCentre, start * 3.0f);  // any non-zero scale: normalised
  EXPECT_TRUE(ball.dragging());
  const glm::quat moved = ball.dragTo(cursorAt(0.2f, 0.0f));
  EXPECT_NEAR(glm::length(moved), 1.0f, kTol);
  ball.endDrag();
  EXPECT_FALSE(ball.dragging());
  EXPECT_EQ(angleBetween(ball.dragTo(cursorAt(-0.9f, 0.3f)), moved), 0.0f);  // the cursor is ignored
  ball.endDrag();                                                            // a second end changes nothing
  EXPECT_EQ(angleBetween(ball.dragTo(kCentre), moved), 0.0f);
}

// orientationAt asks without moving the drag: where the drag ends (and where a resize re-bases it) is
// the last cursor given to dragTo.
TEST(State, OrientationAtMovesNothing) {
  Arcball ball = makeBall();
  ball.beginDrag(kCentre, kIdentity);
  const glm::quat dragged = ball.dragTo(cursorAt(0.3f, 0.1f));
  const glm::quat asked = ball.orientationAt(cursorAt(-0.6f, 0.4f));
  EXPECT_GT(angleBetween(asked, dragged), 0.1f);
  EXPECT_EQ(angleBetween(ball.orientationAt(cursorAt(-0.6f, 0.4f)), asked), 0.0f);  // a query, twice the same
  ball.setViewport(kW / 2, kH);  // re-based at the last dragTo cursor: the resize turns nothing
  EXPECT_TRUE(sameRotation(ball.orientationAt(cursorAt(0.3f, 0.1f)), dragged, kTol));
  ball.endDrag();
  EXPECT_TRUE(sameRotation(ball.orientationAt(kCentre), dragged, kTol));  // ended at the last dragTo cursor
}

TEST(State, BeginDragRejectsANonRotation) {
  Arcball ball = makeBall();
  EXPECT_THROW(ball.beginDrag(kCentre, glm::quat(0, 0, 0, 0)), std::invalid_argument);
  EXPECT_THROW(ball.beginDrag(kCentre, glm::quat(std::nanf(""), 0, 0, 0)), std::invalid_argument);
  EXPECT_FALSE(ball.dragging());
}

TEST(State, NonFiniteCursorNeverGivesNaN) {
  Arcball ball = makeBall();
  ball.beginDrag(cursorAt(0.2f, 0.1f), kIdentity);
  EXPECT_TRUE(isFinite(ball.dragTo(glm::vec2(std::nanf(""), 3.0f))));
  EXPECT_TRUE(isFinite(ball.dragTo(glm::vec2(INFINITY, -INFINITY))));
}

TEST(ArcballDragResult, EqualsBeginDragPlusDragTo) {
  Random random(1401);
  for (const ArcballConstraint constraint : kAllConstraints) {
    for (int n = 0; n < 200; ++n) {
      const glm::quat start = random.unitQuat();
      const int w = static_cast<int>(random.uniform(50, 3000));
      const int h = static_cast<int>(random.uniform(50, 3000));
      const glm::vec2 press = random.cursor(w, h), release = random.cursor(w, h);
      Arcball ball;
      ball.setViewport(w, h);
      ball.beginDrag(press, start, constraint);
      const glm::quat direct = ball.dragTo(release);
      EXPECT_EQ(angleBetween(arcballDragResult(start, w, h, press, release, constraint), direct), 0.0f);
    }
  }
}

}  // namespace
}  // namespace quatview
