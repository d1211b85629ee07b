#pragma once
// What the viewer does with input, apart from any window or GL: the arcball drag, zoom, pan, and the
// keys. Live events and replayed events go through the same handle(), so a replay is exact.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/arcball.h"
#include "core/keyframes.h"
#include "host/input_event.h"
#include "render/renderer.h"

namespace quatview {

// The controls, as listed by `quatview view --help` and the help overlay (H).
extern const char* const kViewerControls;

// How far scroll zooms and where it stops.
inline constexpr float kZoomStep = 1.1f;  // per scroll notch
inline constexpr float kMinZoom = 0.2f, kMaxZoom = 20.0f;

// An orientation typed into the HUD: the rotation, or (rotation empty) why the numbers are none, for the
// HUD to show. Never throws: an overlong number (ImGui reads "1e99999" as infinity), a zero quaternion
// or axis are shown as errors and the viewer goes on.
struct TypedOrientation {
  std::optional<glm::quat> rotation;
  std::string error;
};
TypedOrientation typedQuaternionOrientation(const float wxyz[4]);
TypedOrientation typedAxisAngleOrientation(const float xyzDegrees[4]);

class ViewerController {
 public:
  // `initial` is what R returns to; the window is width x height screen coordinates.
  ViewerController(const ViewSettings& initial, int width, int height);

  // Applies one event; true when the picture may have changed. While the HUD has the mouse or the
  // keyboard (typing in a field), those events are left to it.
  bool handle(const InputEvent& event, bool hudWantsMouse = false, bool hudWantsKeyboard = false);

  const ViewSettings& view() const { return view_; }
  void setOrientation(const glm::quat& orientation);  // unit; e.g. typed into the HUD
  void resetFraming();                                // zoom 1, no pan (F, and after loading a model)
  bool dragging() const { return arcball_.dragging(); }
  glm::vec3 constraintAxis() const { return arcball_.constraintAxis(); }
  bool helpVisible() const { return helpVisible_; }

  // Keyframes (K adds, Backspace removes the last, Space plays or pauses, L loops, Ctrl+S saves).
  const KeyframeTrack& track() const { return track_; }
  void setTrack(KeyframeTrack track);  // e.g. loaded with --keyframes; shows its first key
  bool playing() const { return playing_; }
  double playTime() const { return playTime_; }  // seconds on the track's time line
  void jumpToKey(std::size_t index);             // clicking a key in the HUD
  bool takeSaveKeyframesRequest() { return std::exchange(saveKeyframes_, false); }

  // One-shot requests the loop acts on.
  bool takeQuitRequest() { return std::exchange(quit_, false); }
  bool takeScreenshotRequest() { return std::exchange(screenshot_, false); }
  std::vector<std::string> takeDroppedPaths() { return std::exchange(dropped_, {}); }

 private:
  ArcballConstraint heldConstraint() const;
  void togglePlay();
  void restartDragIfConstraintChanged();

  ViewSettings initial_, view_;
  Arcball arcball_;
  int width_, height_;
  glm::dvec2 cursor_{0.0};
  bool panning_ = false;
  glm::dvec2 panStart_{0.0};
  glm::vec2 panAtStart_{0.0f};
  bool keyX_ = false, keyY_ = false, keyZ_ = false, shift_ = false;
  ArcballConstraint dragConstraint_ = ArcballConstraint::None;
  bool helpVisible_ = false;
  bool quit_ = false, screenshot_ = false, saveKeyframes_ = false;
  KeyframeTrack track_;
  bool playing_ = false;
  double playTime_ = 0;
  std::vector<std::string> dropped_;
};

}  // namespace quatview
