#pragma once
// What the person picked (a click without a drag, or `render --pick`) and measured, GL-free: the
// selection the view outlines and the HUD shows (its node for the scene outline), the measure mode's
// points, and the JSON lines every pick and measurement prints (docs/CLI.md, "Picking").
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/surface_pick.h"
#include "scene/scene.h"

namespace quatview {

// How far (screen coordinates) the pointer may move between a left press and its release for a click:
// a pick, with no rotation applied.
inline constexpr double kClickSlop = 3.0;

// One pick: the frame's pixel asked (column, row from the top-left) and what is drawn there.
struct Pick {
  int x = 0, y = 0;
  std::optional<SurfacePick> surface;  // nothing: the background
};

// Two picked points and how far apart they are, in scene units (world coordinates).
struct Measurement {
  glm::vec3 from{0.0f}, to{0.0f};
  glm::vec3 delta() const { return to - from; }  // along x, y and z
  float distance() const { return glm::length(delta()); }
};

class Selection {
 public:
  // Applies a pick: what it hit is selected (the background clears the selection). In measure mode a
  // hit is also a point: the second completes a measurement, returned; a third starts a new one.
  std::optional<Measurement> add(const Pick& pick);
  // Clears the selection and the measurement's points; false when there was nothing to clear.
  bool clear();
  const std::optional<SurfacePick>& selected() const { return selected_; }
  int selectedNode() const { return selected_ ? selected_->node : -1; }  // -1 nothing selected
  bool measuring() const { return measuring_; }
  void setMeasuring(bool on);  // leaving the mode drops its points
  // The measure mode's points: none, the first of a measurement, or the two of the last one.
  const std::vector<glm::vec3>& points() const { return points_; }
  std::optional<Measurement> measurement() const;  // the last complete one while its points are shown

 private:
  std::optional<SurfacePick> selected_;
  bool measuring_ = false;
  std::vector<glm::vec3> points_;
};

// {"pick":{"x":..,"y":..,"node":..,"nodeName":..,...}} or {"pick":null,"x":..,"y":..}: one line, no
// newline.
std::string pickJson(const Scene& scene, const Pick& pick);
// {"measure":{"from":[..],"to":[..],"distance":..,"delta":[..]}}: one line, no newline.
std::string measurementJson(const Measurement& measurement);
// A float as the shortest text that reads back as the same float ("0.1", "-2.5e-07").
std::string floatText(float value);

}  // namespace quatview
