#pragma once
// What the viewer does with input, apart from any window or GL: the arcball drag, zoom, pan, the keys,
// the HUD's controls, keyframe playback and the file's animation. Live events and replayed events go
// through the same handle(), so a replay is exact: every state that changes the picture comes from an
// event (time from Tick events, HUD use from Control events).
#include <bitset>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/arcball.h"
#include "core/keyframes.h"
#include "core/orbit.h"
#include "render/view_settings.h"
#include "scene/scene.h"
#include "viewer/input_event.h"
#include "viewer/selection.h"
#include "viewer/viewer_control.h"
#include "viewer/viewer_keys.h"

namespace quatview {

// How far scroll zooms and where it stops.
inline constexpr float kZoomStep = 1.1f;  // per scroll notch
inline constexpr float kMinZoom = 0.2f, kMaxZoom = 20.0f;
// The light's keys and limits.
inline constexpr float kExposureStep = 0.5f;  // EV per [ or ]
inline constexpr float kMaxExposure = 10.0f;  // |EV|
// The file's animation: Left/Right step its time; its speed (times real time) stays within these.
inline constexpr double kTimeStep = 0.1;  // seconds
inline constexpr double kMinSpeed = 0.05, kMaxSpeed = 8.0;

// The modes M cycles through: the lit picture, then the Sample Viewer's debug views.
inline constexpr Shading kShadingCycle[] = {
    Shading::Lit,      Shading::BaseColor,     Shading::Metallic,  Shading::Roughness, Shading::Occlusion,
    Shading::Emissive, Shading::ShadingNormal, Shading::Texcoord0, Shading::Texcoord1, Shading::Alpha};
inline constexpr int kShadingCount = static_cast<int>(Shading::Thickness) + 1;  // every Shading
inline constexpr int kToneMapCount = static_cast<int>(ToneMap::None) + 1;       // every ToneMap
const char* shadingLabel(Shading shading);                                      // "base-color", as --shading names it
const char* toneMapLabel(ToneMap toneMap);                                      // "pbr-neutral", as --tonemap names it

// A view preset's key turns the view there by the keyframe track's slerp over this long (Tick time, so a
// replay turns identically), landing exactly on the preset.
inline constexpr double kPresetTurnSeconds = 0.25;

// Where a time line is played: the keyframe track's and the file's animation's.
struct Playhead {
  double time = 0;  // seconds on the time line
  bool playing = false;
  double speed = 1;  // times real time
  // `seconds` of real time pass: while playing, the time moves on by seconds * speed; at `end` it wraps
  // round to `start` (loop; a time line without length has nothing to wrap, and runs on) or stops there.
  void advance(double seconds, double start, double end, bool loop);
};

// The file's animation as the viewer plays it.
struct FileAnimation {
  int index = -1;     // into Scene::animations; -1 none (the rest pose)
  Playhead playhead;  // on the animation's own time line (start-end)
  bool loop = true;   // wraps at the end; else stops there
};

// What the pointer is doing.
enum class Pointer {
  Idle,
  Rotating,  // a left drag: the arcball
  Panning,   // a right or middle drag
};

// What one event did: changed the picture (maybe), and whether the pointer moved the view (a step of a
// drag, a pan or a scroll zoom: the window draws such frames as drafts while the pointer keeps moving).
struct Handled {
  bool changed = false;
  bool movedByPointer = false;
  explicit operator bool() const { return changed; }
};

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
  Handled handle(const InputEvent& event, bool hudWantsMouse = false, bool hudWantsKeyboard = false);

  // A model was opened (at start, dropped, another scene): what it holds, the animation to play from
  // its start (-1 none; it plays when it has a duration) and the camera to look through (-1 the
  // framing one; an index the file does not have is -1). The keyframe track stays.
  void openModel(const Scene& scene, int animation, int camera = -1, int variant = -1);
  // The outline's state (--hide, --isolate, --frame-node on open; node indices the model has): hidden
  // nodes, the isolated node and the framed node (-1 none). A model opened clears it.
  void setNodeChoices(std::vector<int> hidden, int isolated, int framed);
  // The node whose subtree the view is fitted to (the loop frames the renderer on it), -1 the model.
  int framedNode() const { return framedNode_; }
  bool outlineVisible() const { return outlineVisible_; }  // I
  const FileAnimation& animation() const { return animation_; }
  int animationCount() const { return static_cast<int>(animations_.size()); }
  int cameraCount() const { return cameras_; }
  int variantCount() const { return variants_; }
  int sceneCount() const { return scenes_; }
  int scene() const { return scene_; }
  // Time passes for the picture (the loop sends Tick events): keyframes or the file's animation play.
  bool animating() const;

  const ViewSettings& view() const { return view_; }
  void setOrientation(const glm::quat& orientation);  // unit; e.g. a --keyframes track's first key
  void resetFraming();                                // zoom 1, no pan (F, and after loading a model)
  Pointer pointer() const { return pointer_; }
  RotationMode rotationMode() const { return rotation_; }
  void setRotationMode(RotationMode mode);        // ends a drag where it is
  void openWithRotationMode(RotationMode mode) {  // --rotation: the mode Shift+R comes back to
    openedRotation_ = mode;
    setRotationMode(mode);
  }
  // Turns to a view preset (a key, and --view's orientation for the same up turn) over kPresetTurnSeconds.
  void turnToPreset(ViewPreset preset);
  bool turning() const { return turnHead_.playing; }
  glm::vec3 constraintAxis() const { return arcball_.constraintAxis(); }
  bool helpVisible() const { return helpVisible_; }
  // Picking: a left click (press and release within kClickSlop, no rotation applied) at its press's
  // window coordinates. A live loop turns it into a Pick control event (recorded, so a replay picks
  // what the session picked, never where a click went to the HUD); a Pick event asks for the pick,
  // which the loop draws and hands to the selection.
  std::optional<glm::dvec2> takeClick() { return std::exchange(click_, std::nullopt); }
  std::optional<glm::dvec2> takePickRequest() { return std::exchange(pickRequest_, std::nullopt); }
  Selection& selection() { return selection_; }
  const Selection& selection() const { return selection_; }

  // Keyframes (K adds, Backspace removes the last, Space plays or pauses, L loops, Ctrl+S saves).
  const KeyframeTrack& track() const { return track_; }
  void setTrack(KeyframeTrack track);                              // e.g. loaded with --keyframes; shows its first key
  const Playhead& keyframePlayhead() const { return keyframes_; }  // on the track's time line (speed 1)
  bool playing() const { return keyframes_.playing; }
  double playTime() const { return keyframes_.time; }
  void jumpToKey(std::size_t index);  // a key clicked in the HUD (a JumpToKey control)
  bool takeSaveKeyframesRequest() { return take(Request::SaveKeyframes); }

  // One-shot requests the loop acts on.
  bool takeQuitRequest() { return take(Request::Quit); }
  bool screenshotRequested() const { return requests_[static_cast<std::size_t>(Request::Screenshot)]; }
  bool takeScreenshotRequest() { return take(Request::Screenshot); }
  // Shift+S: a screenshot of the window as shown, the HUD over the scene.
  bool screenshotWithHudRequested() const { return requests_[static_cast<std::size_t>(Request::ScreenshotWithHud)]; }
  bool takeScreenshotWithHudRequest() { return take(Request::ScreenshotWithHud); }
  bool takeOpenFileRequest() { return take(Request::OpenFile); }  // Ctrl+O: the HUD's file browser
  std::vector<std::string> takeDroppedPaths() { return std::exchange(dropped_, {}); }
  std::optional<int> takeSceneRequest() { return std::exchange(sceneRequest_, std::nullopt); }  // Shift+G, the HUD
  // Page Down (+1) / Page Up (-1): the next or previous model of the folder.
  std::optional<int> takeFolderStep() { return std::exchange(folderStep_, std::nullopt); }

 private:
  // Requests of a key for the loop (several may wait at once).
  enum class Request { Quit, Screenshot, ScreenshotWithHud, OpenFile, SaveKeyframes, Count };
  bool take(Request request) {
    const bool asked = requests_[static_cast<std::size_t>(request)];
    requests_.reset(static_cast<std::size_t>(request));
    return asked;
  }
  // The keys that constrain a drag while held (X, Y, Z, Shift).
  enum class HeldKey { X, Y, Z, Shift, Count };
  bool held(HeldKey key) const { return heldKeys_[static_cast<std::size_t>(key)]; }

  ArcballConstraint heldConstraint() const;
  void togglePlay();
  void stopPointer();                  // ends a drag or a pan where it is
  void stopTurn();                     // a preset's turn stops where it is (another input takes over)
  void resetDisplay();                 // Shift+R
  glm::quat dragTo(glm::vec2 cursor);  // the drag's orientation there (the arcball's or the orbit's)
  void restartDragIfConstraintChanged();
  Handled handleButton(const InputEvent& e, bool hudWantsMouse);
  bool handleKey(const InputEvent& e);
  bool run(KeyCommand command);
  bool handleControl(const InputEvent& e);
  bool handleTick(double seconds);
  // The file's animation: choose one, play or pause, move its time (clamped; pauses).
  void selectAnimation(int index);
  void playAnimation(bool play);
  void seekAnimation(double time);
  double animationStart() const;
  double animationEnd() const;

  ViewSettings initial_, view_;
  Arcball arcball_;
  Orbit orbit_;
  RotationMode rotation_ = RotationMode::Arcball, openedRotation_ = RotationMode::Arcball;
  KeyframeTrack turn_;  // a preset's turn: from the orientation at the key to the preset
  Playhead turnHead_;
  int width_, height_;
  glm::dvec2 cursor_{0.0};
  Pointer pointer_ = Pointer::Idle;
  glm::dvec2 pressAt_{0.0};  // where the left button went down
  bool dragMoved_ = false;   // the pointer left kClickSlop of pressAt_: a drag, not a click
  std::optional<glm::dvec2> click_, pickRequest_;
  Selection selection_;
  glm::dvec2 panStart_{0.0};
  glm::vec2 panAtStart_{0.0f};
  std::bitset<static_cast<std::size_t>(HeldKey::Count)> heldKeys_;
  ArcballConstraint dragConstraint_ = ArcballConstraint::None;
  bool helpVisible_ = false;
  bool outlineVisible_ = false;
  int nodes_ = 0;  // of the open model
  int framedNode_ = -1;
  std::bitset<static_cast<std::size_t>(Request::Count)> requests_;
  KeyframeTrack track_;
  Playhead keyframes_;
  std::vector<std::string> dropped_;
  // The open model: each animation's start and end (seconds), its cameras and scenes.
  std::vector<std::pair<double, double>> animations_;
  int cameras_ = 0, variants_ = 0, scenes_ = 0, scene_ = -1;
  FileAnimation animation_;
  std::optional<int> sceneRequest_;
  std::optional<int> folderStep_;
};

}  // namespace quatview
