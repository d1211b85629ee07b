#pragma once
// The heads-up display (Dear ImGui over the window): the orientation as a quaternion and as axis and
// angle, the model, triangles and frame time, fields to type an orientation, the help overlay and the
// last load error. Drawn after the scene, so screenshots of the scene never contain it.
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/keyframes.h"

struct GLFWwindow;

namespace quatview {

struct HudInfo {
  std::string modelName;
  std::size_t triangles = 0;
  double frameMilliseconds = 0;    // mean of the recent frames
  glm::vec3 constraintAxis{0.0f};  // non-zero while a drag is constrained
  std::string error;               // the last failed load, shown until the next success
  bool showStats = true;           // false with --no-hud
  bool showHelp = false;
  std::optional<glm::quat> recovered;    // the orientation read back from the last frame's pixels
  double recoveredErrorDegrees = 0;      // its angle to the orientation the arcball holds
  glm::quat measuredFor{1, 0, 0, 0};     // the orientation `recovered` was measured at
  const KeyframeTrack* track = nullptr;  // listed with a time line when it has keys
  double playTime = 0;                   // seconds, the play head
  bool playing = false;
};

// What the user did in the HUD this frame.
struct HudActions {
  std::optional<glm::quat> typedOrientation;  // a quaternion or axis-angle typed and confirmed
  std::optional<std::size_t> jumpToKey;       // a key clicked in the list or on the time line
};

class Hud {
 public:
  explicit Hud(GLFWwindow* window);  // after the window's own callbacks are installed: ImGui chains them
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  bool wantsMouse() const;     // the pointer is over a HUD window
  bool wantsKeyboard() const;  // a HUD text field is being edited
  // Draws over the default framebuffer.
  HudActions draw(const HudInfo& info, const glm::quat& orientation);

 private:
  float typedQuaternion_[4] = {1, 0, 0, 0};                    // w, x, y, z
  float typedAxisAngle_[4] = {0, 1, 0, 0};                     // x, y, z, degrees
  bool editingQuaternion_ = false, editingAxisAngle_ = false;  // a field has the keyboard
  std::string typedError_;                                     // why the last typed value was not applied
  void drawKeyframes(const HudInfo& info, HudActions& actions);
};

}  // namespace quatview
