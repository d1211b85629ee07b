#pragma once
// The heads-up display (Dear ImGui over the window): the orientation as a quaternion and as axis and
// angle, the model, triangles and the last full frame's and draft's times, fields to type an
// orientation, the file's warnings, its animation (list, play/pause, time, speed, loop), its cameras
// and scenes, the light (image light, tone mapper, exposure, shading, background), the modes not at
// their default with a notice of each change (bottom left), the help overlay (at the right, the scene
// shown scaled beside it), the file browser (Ctrl+O, hud_files.h), the last load error and the axes
// gizmo. Drawn after the scene, so S's screenshots never contain it (Shift+S's do). What the user does
// in it comes back as Control events (a file chosen: a Drop), which the loop handles (and records) like keys.
//
// Layout (hud_layout.h): every panel stays inside the window and off the disc the model is framed in;
// a panel that has no room beside that disc opens collapsed (its title bar, in a corner), and collapses
// again whenever the window's size changes. Text and spacing follow the monitor's content scale (or
// --hud-scale), never the window's size.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/keyframes.h"
#include "scene/scene.h"
#include "viewer/hud_layout.h"
#include "viewer/input_event.h"
#include "viewer/orientation_draft.h"
#include "viewer/scene_outline.h"
#include "viewer/viewer.h"
#include "window/hud_files.h"
#include "window/hud_outline.h"
#include "window/hud_selection.h"
#include "window/window_host.h"

struct GLFWwindow;

namespace quatview {

// What the pixels say the orientation is: Horn's method on a small coordinates pass of the last full
// frame (window/view_session.cpp measures it).
struct SelfCheck {
  std::optional<glm::quat> recovered;  // none before the first measure, or with nothing on screen
  double errorDegrees = 0;             // its angle to the orientation the arcball holds
  bool paused = false;                 // not measured: a posed model is not rigid (Horn's method assumes it)
};

// What the HUD shows in one frame, built anew by the loop each frame: values, and the two large things
// the HUD lists (the open model's animations, cameras and scenes; the keyframe track) by reference.
struct HudModel {
  HudModel(const Scene& openScene, const KeyframeTrack& keyframeTrack) : scene(openScene), track(keyframeTrack) {}

  const Scene& scene;          // the open model: its animations, cameras and scenes
  const KeyframeTrack& track;  // listed with a time line when it has keys
  std::string modelName;
  std::size_t triangles = 0;
  std::string frameTimes;  // the last full frame's and draft's times (FrameTimes::hudLine)
  glm::quat orientation{1, 0, 0, 0};
  glm::vec3 constraintAxis{0.0f};                 // non-zero while a drag is constrained
  RotationMode rotation = RotationMode::Arcball;  // what a left drag does (named when it is the orbit)
  std::string error;                              // the last failed load or write, shown until the next success
  std::vector<std::string> warnings;              // the open file's (loadGltf's), one line each
  std::vector<std::string> modes;                 // the modes not at their default (hud_status.h)
  std::string notice;                             // a mode just switched, for kNoticeSeconds
  bool showStats = true;                          // false with --no-hud
  bool showHelp = false;
  const SceneOutline* outline = nullptr;  // the outline panel (I), when shown
  int framedNode = -1;                    // the node the view is fitted to (the outline's frame)
  int selectedNode = -1;                  // highlighted in the outline, its parents opened (-1 none)
  SelfCheck selfCheck;
  Playhead keyframes;              // the track's play head
  FileAnimation animation;         // the file's animation as it plays
  ViewSettings view;               // the light, shading, background and camera shown
  bool environmentLoaded = false;  // an image light exists (not --environment none)
  float scale = 1;                 // the content scale: font size and spacing (1 = 13 px text)
  HudSelection selection;          // what is picked and measured (hud_selection.h)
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
  bool wantsKeyboard() const;  // a HUD text field is being edited (a typed orientation too)
  // Draws over the default framebuffer; `typed` (the window's key presses and characters since the last
  // frame, in order) edits a typed orientation when one of its fields has the focus.
  HudActions draw(const HudModel& model, const std::vector<TypedKey>& typed = {});
  // Ctrl+O: the file browser on `folder`, the recent files below it (hud_files.h). What is chosen comes
  // back as a Drop event.
  void openFiles(const std::string& folder, std::vector<std::string> recent) { files_.open(folder, std::move(recent)); }
  // Where the last frame put each panel and the gizmo, in window pixels, and what it said (for --hud-layout).
  const HudLayout& layout() const { return layout_; }

 private:
  void setScale(float scale);  // rebuilds the font at 13 * scale pixels and scales the style
  void build(const HudModel& model, HudActions& actions);
  bool beginPanel(const char* name, PanelPlace place);  // ImGui::Begin at its place; endPanel always
  void endPanel(const char* name);                      // records where the panel is (layout()), then ImGui::End
  float fieldWidth(float fonts, float labelFonts) const;
  std::map<std::string, bool> collapsed_;  // each panel's state in the last frame
  float panelWidth_ = 0;                   // of the panel being built: its strip's width, 0 when it sizes itself
  void drawGizmo(const glm::quat& orientation);
  void drawStats(const HudModel& model, HudActions& actions);
  float scale_ = 0;          // of the font built; 0 before the first
  std::string shownPanels_;  // which panels the last frame had, and the display: a change is laid out first
  HudLayout layout_;
  // The typed orientations: w,x,y,z and axis, degrees (only one is edited at a time).
  OrientationDraft quaternionDraft_{DraftForm::Quaternion}, axisAngleDraft_{DraftForm::AxisAngle};
  GLFWwindow* window_;  // its clipboard, for Ctrl+V into a field
  FileBrowserPanel files_;
  // Feeds `typed` to the draft being edited; a rotation applied comes back as an Orientation event.
  void editDrafts(const std::vector<TypedKey>& typed, HudActions& actions);
  void drawDraft(OrientationDraft& draft, OrientationDraft& other, const char* label, bool& clickedField);
  void drawKeyframes(const HudModel& model, HudActions& actions);
  void drawAnimation(const HudModel& model, HudActions& actions);
  void drawCamerasAndScenes(const HudModel& model, HudActions& actions);
  void drawLight(const HudModel& model, HudActions& actions);
  void drawWarnings(const HudModel& model);
  void drawModes(const HudModel& model);  // the switched modes and the notice, bottom left
  void drawHelp();                        // at the right; the scene is shown beside it
  bool displayChanged_ = false;           // this frame's display differs from the last: panels laid out anew
  ImVec2 lastDisplay_{0, 0};
  // ImGui's input as the last frame saw it (ImGui 1.86 keeps it in ImGuiIO, under these names): the
  // layout pass is given this, so it sees no new click, key or character, and only the frame shown acts
  // on the input.
  struct Input {
    ImVec2 MousePos;
    bool MouseDown[5] = {};
    bool KeysDown[512] = {};
    bool KeyCtrl = false, KeyShift = false, KeyAlt = false, KeySuper = false;
  };
  Input shownInput_;      // of the last frame shown
  OutlinePanel outline_;  // the scene outline (I)
};

}  // namespace quatview
