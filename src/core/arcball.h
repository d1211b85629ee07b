// Ken Shoemake's ARCBALL (Graphics Interface '92; code in Graphics Gems IV, "Arcball Rotation Control"),
// GLM only: no GL, no windowing, so it is tested without a display.
//
// The cursor is mapped onto a unit ball drawn in the viewport (centre = viewport centre, radius =
// min(w, h)/2, y up, z towards the viewer); a drag from p0 to p1 gives q = [p0·p1, p0×p1], which turns
// by TWICE the arc from p0 to p1 about p0×p1 (the sandwich q p q^-1 doubles the angle in q), and
//     orientation = normalise(q_drag * q_at_drag_start),
// always from the drag start, never incrementally: a drag's result depends only on where it was pressed
// and where the cursor is now, so a closed drag returns exactly to the start orientation.
//
// Constraints (view-space axes): the two points are projected onto the great circle perpendicular to
// the axis (Shoemake's ConstrainToAxis), so the rotation is about that axis by twice the arc between
// the projected points. Nearest picks, at drag start, the axis whose constrained press point is nearest
// the press point itself (Shoemake's NearestConstraintAxis; ties go to X, then Y).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace quatview {

// Which view-space axis a drag turns about; Nearest = Shoemake's snap (Shift) to the nearest of X, Y, Z.
enum class ArcballConstraint { None, X, Y, Z, Nearest };

// One arcball controller: a viewport, and the state of at most one drag.
class Arcball {
 public:
  // Window size in screen coordinates (not framebuffer pixels), both > 0; non-positive sizes (a
  // minimised window) are ignored. Default 1x1. Changes the ball, never the orientation: during a drag
  // the drag is re-based at the last cursor, so dragTo(that cursor) still gives what it gave before.
  void setViewport(int width, int height);

  // Window coordinates (pixels, origin top-left, y down) -> unit vector, y up, z >= 0 towards the
  // viewer; outside the ball -> nearest rim point (z = 0). A non-finite cursor maps to the centre (0,0,1).
  glm::vec3 mapToSphere(glm::vec2 cursor) const;

  // Starts (or restarts) a drag at `cursor` (window coordinates) from `orientation` (any non-zero
  // finite scale; normalised here, throws std::invalid_argument otherwise). Nearest is resolved here.
  void beginDrag(glm::vec2 cursor, const glm::quat& orientation,
                 ArcballConstraint constraint = ArcballConstraint::None);

  // Moves the drag to `cursor` (window coordinates) and returns orientationAt(cursor). The cursor is
  // recorded as the last one: setViewport re-bases the drag there and endDrag ends it there. Outside a
  // drag the cursor is ignored.
  glm::quat dragTo(glm::vec2 cursor);

  // The orientation a drag to `cursor` gives: q_drag * q_start, unit, never NaN. Depends only on the
  // press point and `cursor`. Outside a drag: the orientation the last drag ended at (identity before
  // any drag); the cursor is ignored.
  glm::quat orientationAt(glm::vec2 cursor) const;

  // Ends the drag; its final orientation is that of the last cursor given to beginDrag/dragTo.
  void endDrag();

  // True between beginDrag and endDrag.
  bool dragging() const;

  // The unit view-space axis the current drag is constrained to (Nearest already resolved); the zero
  // vector when unconstrained or not dragging.
  glm::vec3 constraintAxis() const;

  // [from·to, from×to] (scalar first) for unit `from`, `to`: unit, turns by twice the arc between them
  // about from×to; from = to gives [1, 0], from = -to gives [-1, 0] (a full 360° turn). No normalisation.
  static glm::quat dragQuaternion(const glm::vec3& from, const glm::vec3& to);

  // Shoemake's ConstrainToAxis for a unit `point` and unit `axis`: point - (point·axis)axis, negated if
  // its z < 0 (kept on the front half), normalised. At the axis pole (projection shorter than 1e-6):
  // (1,0,0) if the axis is ±Z, else normalise(-axis.y, axis.x, 0). Always a unit vector ⟂ axis.
  static glm::vec3 constrainToAxis(const glm::vec3& point, const glm::vec3& axis);

 private:
  // The point the drag rotates from/to: the sphere point, constrained when an axis is in use.
  glm::vec3 constrained(const glm::vec3& spherePoint) const;

  int width_ = 1, height_ = 1;  // screen coordinates, > 0
  bool dragging_ = false;
  glm::vec3 startPoint_{0.0f, 0.0f, 1.0f};              // press point on the ball (unconstrained)
  glm::quat startOrientation_{1.0f, 0.0f, 0.0f, 0.0f};  // unit, at drag start
  glm::vec3 axis_{0.0f};                                // unit constraint axis, or zero
  glm::vec2 lastCursor_{0.0f};                          // last cursor given to beginDrag/dragTo
  glm::quat restOrientation_{1.0f, 0.0f, 0.0f, 0.0f};   // where the last drag ended (unit)
};

// The orientation a whole recorded drag gives, for tests and replays: `start` orientation (non-zero),
// viewport width x height (screen coordinates, > 0, else std::invalid_argument), and the cursor at press
// and at release (window coordinates); intermediate points do not matter (path independence).
glm::quat arcballDragResult(const glm::quat& start, int width, int height, glm::vec2 press, glm::vec2 release,
                            ArcballConstraint constraint = ArcballConstraint::None);

}  // namespace quatview
