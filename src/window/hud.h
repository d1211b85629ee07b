#pragma once
// The heads-up display (Dear ImGui over the window): the orientation as a quaternion and as axis and
// angle, the model, triangles and frame time, fields to type an orientation, the file's animation
// (list, play/pause, time, speed, loop), its cameras and scenes, the light (image light, tone mapper,
// exposure, shading, background), the help overlay, the last load error and the axes gizmo. Drawn after
// the scene, so screenshots of the scene never contain it. What the user does in it comes back as
// Control events, which the loop handles (and records) like keys.
//
// Layout (hud_layout.h): every panel stays inside the window and off the disc the model is framed in;
// a panel that has no room beside that disc opens collapsed (its title bar, in a corner). Text and
// spacing follow the monitor's content scale (or --hud-scale).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/keyframes.h"
#include "scene/scene.h"
#include "viewer/hud_layout.h"
#include "viewer/input_event.h"
#include "viewer/viewer.h"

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
  const Scene* scene = nullptr;              // the open model: its animations, cameras and scenes
  const FileAnimation* animation = nullptr;  // the file's animation as it plays
  const ViewSettings* view = nullptr;        // the light, shading, background and camera shown
  bool environmentLoaded = false;            // an image light exists (not --environment none)
  bool selfCheckPaused = false;              // the pixels' orientation is not measured (a posed model)
  float scale = 1;                           // the content scale: font size and spacing (1 = 13 px text)
};

// What the user did in the HUD this frame: Control events (viewer.h), for the loop to handle.
struct HudActions {
  std::vector<InputEvent> events;
  // Draw one more frame: ImGui saw a click or a key this frame, and what it captures (wantsKeyboard,
  // wantsMouse: a click outside a field releases the keyboard) is only updated at the next frame's start.
  bool settle = false;
};

enum class PanelPlace { TopLeft, TopRight };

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
  // Where the last frame put each panel and the gizmo, in window pixels (for --hud-layout).
  const HudLayout& layout() const { return layout_; }

 private:
  void setScale(float scale);  // rebuilds the font at 13 * scale pixels and scales the style
  void build(const HudInfo& info, const glm::quat& orientation, HudActions& actions);
  bool beginPanel(const char* name, PanelPlace place);  // ImGui::Begin at its place; endPanel always
  void endPanel(const char* name);                      // records where the panel is (layout()), then ImGui::End
  float fieldWidth(float fonts, float labelFonts) const;
  std::map<std::string, bool> collapsed_;  // each panel's state in the last frame
  float panelWidth_ = 0;                   // of the panel being built: its strip's width, 0 when it sizes itself
  void drawGizmo(const glm::quat& orientation);
  void drawStats(const HudInfo& info, const glm::quat& orientation, HudActions& actions);
  float scale_ = 0;          // of the font built; 0 before the first
  std::string shownPanels_;  // which panels the last frame had, and the display: a change is laid out first
  HudLayout layout_;
  float typedQuaternion_[4] = {1, 0, 0, 0};                    // w, x, y, z
  float typedAxisAngle_[4] = {0, 1, 0, 0};                     // x, y, z, degrees
  bool editingQuaternion_ = false, editingAxisAngle_ = false;  // a field has the keyboard
  std::string typedError_;                                     // why the last typed value was not applied
  void drawKeyframes(const HudInfo& info, HudActions& actions);
  void drawAnimation(const HudInfo& info, HudActions& actions);
  void drawCamerasAndScenes(const HudInfo& info, HudActions& actions);
  void drawLight(const HudInfo& info, HudActions& actions);
};

}  // namespace quatview
