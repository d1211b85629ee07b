#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>  // key and button numbers only

#include "core/framing.h"
#include "core/rotation.h"

namespace quatview {

const char* const kViewerControls =
    "left drag       rotate (Shoemake arcball)\n"
    "  + hold X/Y/Z  about the view's x, y or z axis only\n"
    "  + hold Shift  about the nearest of the three\n"
    "right/middle drag  pan\n"
    "scroll          zoom (dolly)\n"
    "R               reset orientation, zoom, pan and projection\n"
    "F               frame the model (zoom and pan back)\n"
    "O               orthographic / perspective\n"
    "S               save a screenshot PNG (path printed)\n"
    "K               add the orientation as a keyframe (1 s after the last)\n"
    "Backspace       remove the last keyframe\n"
    "Space           play / pause the keyframes (slerp)\n"
    "L               loop the keyframes on / off\n"
    "Ctrl+S          save the keyframes (--keyframes FILE, or quatview_keyframes.json)\n"
    "P               play / pause the file's animation (the first plays on open)\n"
    "N               next animation of the file (after the last: none, the rest pose)\n"
    "Left / Right    the file's animation 0.1 s back / on (pauses it)\n"
    "C               next camera of the file (after the last: the framing camera)\n"
    "Shift+G         next scene of the file (reloads it)\n"
    "G               ground grid on / off (under the model, across its up axis)\n"
    "W               wireframe on / off (the triangles' edges over the model)\n"
    "E               image-based light on / off\n"
    "B               background: colour / blurred environment\n"
    "T               next tone mapper (pbr-neutral, aces, none)\n"
    "[ / ]           exposure -/+ 0.5 EV\n"
    "M               next shading: lit, then the debug views (base-color ... alpha)\n"
    "Page Down / Up  next / previous .gltf or .glb of the model's folder (name order)\n"
    "H               this help\n"
    "Esc, Q          quit\n"
    "drop a .gltf/.glb on the window to open it\n"
    "(a model that fails to load is shown as an error; the one before stays)\n";

namespace {

constexpr const char* kShadingLabels[] = {
    "lit",       "unlit",     "normals",  "silhouette",     "coordinates", "base-color", "metallic",
    "roughness", "occlusion", "emissive", "shading-normal", "texcoord0",   "texcoord1",  "alpha"};
constexpr const char* kToneMapLabels[] = {"pbr-neutral", "aces", "none"};
static_assert(std::size(kToneMapLabels) == kToneMapCount && std::size(kShadingLabels) == kShadingCount,
              "a label for every value");

// A control's value as an index within [lowest, count): nullopt when it is not one (a bad recording).
std::optional<int> indexValue(double value, int lowest, int count) {
  if (!(value >= lowest && value < count) || value != std::floor(value)) return std::nullopt;
  return static_cast<int>(value);
}

// "" when all four are finite, else which one is not.
std::string firstNonFinite(const float values[4], const char* const names[4]) {
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(values[i])) return std::string(names[i]) + " is not a finite number (too long, or not a number)";
  return "";
}

}  // namespace

const char* shadingLabel(Shading shading) { return kShadingLabels[static_cast<int>(shading)]; }
const char* toneMapLabel(ToneMap toneMap) { return kToneMapLabels[static_cast<int>(toneMap)]; }

TypedOrientation typedQuaternionOrientation(const float wxyz[4]) {
  static const char* const kNames[4] = {"w", "x", "y", "z"};
  if (std::string why = firstNonFinite(wxyz, kNames); !why.empty()) return {std::nullopt, why};
  const std::optional<glm::quat> q = normalizedRotation(glm::quat(wxyz[0], wxyz[1], wxyz[2], wxyz[3]));
  if (!q) return {std::nullopt, "a zero quaternion is not a rotation"};
  return {q, ""};
}

TypedOrientation typedAxisAngleOrientation(const float xyzDegrees[4]) {
  static const char* const kNames[4] = {"the axis x", "the axis y", "the axis z", "the angle"};
  if (std::string why = firstNonFinite(xyzDegrees, kNames); !why.empty()) return {std::nullopt, why};
  const glm::vec3 axis(xyzDegrees[0], xyzDegrees[1], xyzDegrees[2]);
  if (axis == glm::vec3(0.0f)) return {std::nullopt, "a zero axis has no direction"};
  // Degrees modulo 720 (the quaternion's period) keep a huge angle meaningful in float.
  const double degrees = std::fmod(static_cast<double>(xyzDegrees[3]), 720.0);
  try {
    return {rotationFromAxisAngle(axis, static_cast<float>(glm::radians(degrees))), ""};
  } catch (const std::invalid_argument& e) {  // everything it refuses was checked above: a safety net
    return {std::nullopt, e.what()};
  }
}

ViewerController::ViewerController(const ViewSettings& initial, int width, int height)
    : initial_(initial), view_(initial), width_(width), height_(height) {
  arcball_.setViewport(width, height);
}

void ViewerController::setOrientation(const glm::quat& orientation) {
  if (arcball_.dragging()) arcball_.endDrag();
  view_.orientation = glm::normalize(orientation);
}

void ViewerController::resetFraming() {
  view_.zoom = 1.0f;
  view_.pan = glm::vec2(0.0f);
}

void ViewerController::setTrack(KeyframeTrack track) {
  track_ = std::move(track);
  playing_ = false;
  if (!track_.empty()) jumpToKey(0);
}

void ViewerController::jumpToKey(std::size_t index) {
  if (index >= track_.size()) return;
  if (arcball_.dragging()) arcball_.endDrag();
  playing_ = false;
  playTime_ = track_.keys()[index].time;
  view_.orientation = track_.keys()[index].orientation;
}

void ViewerController::togglePlay() {
  if (track_.empty()) return;
  if (playing_) {
    playing_ = false;
    return;
  }
  if (arcball_.dragging()) arcball_.endDrag();
  // Playing from the end (or from outside the track) starts again at the first key.
  if (playTime_ >= track_.endTime() || playTime_ < track_.startTime()) playTime_ = track_.startTime();
  playing_ = true;
  view_.orientation = track_.sample(playTime_);
}

void ViewerController::openModel(const Scene& scene, int animation, int camera) {
  animations_.clear();
  for (const Animation& a : scene.animations) animations_.emplace_back(a.start, a.end);
  cameras_ = static_cast<int>(scene.cameras.size());
  scenes_ = static_cast<int>(scene.scenes.size());
  scene_ = scene.sceneIndex;
  view_.camera = camera >= 0 && camera < cameras_ ? camera : -1;
  const double speed = animation_.speed;
  const bool loop = animation_.loop;
  animation_ = FileAnimation{};
  animation_.speed = speed;  // the user's choices outlive the model
  animation_.loop = loop;
  selectAnimation(animation);
}

double ViewerController::animationStart() const {
  return animation_.index >= 0 ? animations_[static_cast<std::size_t>(animation_.index)].first : 0.0;
}
double ViewerController::animationEnd() const {
  return animation_.index >= 0 ? animations_[static_cast<std::size_t>(animation_.index)].second : 0.0;
}

// A new animation starts from its beginning and plays (as the Sample Viewer and F3D do), unless it
// has no duration: then there is nothing to play.
void ViewerController::selectAnimation(int index) {
  animation_.index = index >= 0 && index < animationCount() ? index : -1;
  animation_.time = animationStart();
  animation_.playing = animationEnd() > animationStart();
}

void ViewerController::playAnimation(bool play) {
  if (!play || animationEnd() <= animationStart()) {
    animation_.playing = false;
    return;
  }
  if (!animation_.playing && animation_.time >= animationEnd()) animation_.time = animationStart();  // again
  animation_.playing = true;
}

void ViewerController::seekAnimation(double time) {
  animation_.playing = false;
  animation_.time = std::clamp(time, animationStart(), animationEnd());
}

bool ViewerController::animating() const { return (playing_ && !track_.empty()) || animation_.playing; }

ArcballConstraint ViewerController::heldConstraint() const {
  if (keyX_) return ArcballConstraint::X;
  if (keyY_) return ArcballConstraint::Y;
  if (keyZ_) return ArcballConstraint::Z;
  if (shift_) return ArcballConstraint::Nearest;
  return ArcballConstraint::None;
}

// Pressing or releasing X, Y, Z or Shift mid-drag continues the drag from where it is, under the new
// constraint, so the model never jumps.
void ViewerController::restartDragIfConstraintChanged() {
  if (!arcball_.dragging() || heldConstraint() == dragConstraint_) return;
  dragConstraint_ = heldConstraint();
  const glm::vec2 cursor(cursor_);
  view_.orientation = arcball_.dragTo(cursor);
  arcball_.beginDrag(cursor, view_.orientation, dragConstraint_);
}

bool ViewerController::handle(const InputEvent& e, bool hudWantsMouse, bool hudWantsKeyboard) {
  movedByPointer_ = false;
  switch (e.type) {
    case InputType::CursorMove: {
      cursor_ = {e.x, e.y};
      if (arcball_.dragging()) {
        view_.orientation = arcball_.dragTo(glm::vec2(cursor_));
        movedByPointer_ = true;
        return true;
      }
      if (panning_) {
        // In radii per screen unit: the fitted view spans 2 * 1.05 radii across the smaller side.
        const double scale = 2.0 * kFramingMargin / std::min(width_, height_) / view_.zoom;
        const glm::dvec2 delta = cursor_ - panStart_;
        view_.pan = panAtStart_ + glm::vec2(static_cast<float>(-delta.x * scale), static_cast<float>(delta.y * scale));
        movedByPointer_ = true;
        return true;
      }
      return false;
    }
    case InputType::MouseButton: {
      cursor_ = {e.x, e.y};
      const bool press = e.action == GLFW_PRESS;
      if (e.button == GLFW_MOUSE_BUTTON_LEFT) {
        if (press && !hudWantsMouse && !panning_) {
          playing_ = false;  // a drag takes over from the keyframes (the file's animation plays on)
          shift_ = shift_ || (e.mods & GLFW_MOD_SHIFT);
          dragConstraint_ = heldConstraint();
          arcball_.beginDrag(glm::vec2(cursor_), view_.orientation, dragConstraint_);
          return false;
        }
        if (!press && arcball_.dragging()) {
          view_.orientation = arcball_.dragTo(glm::vec2(cursor_));
          arcball_.endDrag();
          return true;
        }
      } else if (e.button == GLFW_MOUSE_BUTTON_RIGHT || e.button == GLFW_MOUSE_BUTTON_MIDDLE) {
        if (press && !hudWantsMouse && !arcball_.dragging()) {
          panning_ = true;
          panStart_ = cursor_;
          panAtStart_ = view_.pan;
        } else if (!press) {
          panning_ = false;
        }
      }
      return false;
    }
    case InputType::Key: {
      const bool down = e.action != GLFW_RELEASE;
      switch (e.key) {  // held keys are tracked even while the HUD types, so none stays stuck
        case GLFW_KEY_X: keyX_ = down; break;
        case GLFW_KEY_Y: keyY_ = down; break;
        case GLFW_KEY_Z: keyZ_ = down; break;
        case GLFW_KEY_LEFT_SHIFT:
        case GLFW_KEY_RIGHT_SHIFT: shift_ = down; break;
        default: break;
      }
      restartDragIfConstraintChanged();
      if (e.action != GLFW_PRESS || hudWantsKeyboard) return false;
      return handleKey(e);
    }
    case InputType::Scroll: {
      if (hudWantsMouse || e.y == 0) return false;
      view_.zoom = std::clamp(view_.zoom * std::pow(kZoomStep, static_cast<float>(e.y)), kMinZoom, kMaxZoom);
      movedByPointer_ = true;
      return true;
    }
    case InputType::Resize: {
      width_ = e.width;
      height_ = e.height;
      arcball_.setViewport(width_, height_);
      return true;
    }
    case InputType::Drop: dropped_.insert(dropped_.end(), e.paths.begin(), e.paths.end()); return false;
    case InputType::Tick: return handleTick(e.seconds);
    case InputType::Control: return handleControl(e);
  }
  return false;
}

// A key press (not a release or repeat) the HUD did not take.
bool ViewerController::handleKey(const InputEvent& e) {
  switch (e.key) {
    case GLFW_KEY_R:
      if (arcball_.dragging()) arcball_.endDrag();
      panning_ = false;
      view_.orientation = initial_.orientation;
      view_.projection = initial_.projection;
      resetFraming();
      return true;
    case GLFW_KEY_F: resetFraming(); return true;
    case GLFW_KEY_O:
      view_.projection =
          view_.projection == Projection::Perspective ? Projection::Orthographic : Projection::Perspective;
      return true;
    case GLFW_KEY_S:
      if (e.mods & GLFW_MOD_CONTROL)
        saveKeyframes_ = true;
      else
        screenshot_ = true;
      return false;
    case GLFW_KEY_K:
      track_.add(track_.empty() ? 0.0 : track_.endTime() + 1.0, view_.orientation);
      playTime_ = track_.endTime();
      return true;
    case GLFW_KEY_BACKSPACE:
      if (track_.empty()) return false;
      track_.removeLast();
      playing_ = playing_ && !track_.empty();
      return true;
    case GLFW_KEY_SPACE: togglePlay(); return true;
    case GLFW_KEY_L: track_.setLoop(!track_.loops()); return true;
    case GLFW_KEY_P: playAnimation(!animation_.playing); return true;
    case GLFW_KEY_N:
      if (animations_.empty()) return false;
      selectAnimation(animation_.index + 1 < animationCount() ? animation_.index + 1 : -1);
      return true;
    case GLFW_KEY_LEFT: seekAnimation(animation_.time - kTimeStep); return true;
    case GLFW_KEY_RIGHT: seekAnimation(animation_.time + kTimeStep); return true;
    case GLFW_KEY_C:
      if (cameras_ == 0) return false;
      view_.camera = view_.camera + 1 < cameras_ ? view_.camera + 1 : -1;
      return true;
    case GLFW_KEY_G:
      if (!(e.mods & GLFW_MOD_SHIFT)) {
        view_.grid = !view_.grid;
        return true;
      }
      if (scenes_ < 2) return false;
      sceneRequest_ = (std::max(scene_, 0) + 1) % scenes_;
      return false;
    case GLFW_KEY_W: view_.wireframe = !view_.wireframe; return true;
    case GLFW_KEY_E: view_.environmentLight = !view_.environmentLight; return true;
    case GLFW_KEY_B:
      view_.backgroundKind =
          view_.backgroundKind == BackgroundKind::Color ? BackgroundKind::Environment : BackgroundKind::Color;
      return true;
    case GLFW_KEY_T:
      view_.toneMap = static_cast<ToneMap>((static_cast<int>(view_.toneMap) + 1) % kToneMapCount);
      return true;
    case GLFW_KEY_LEFT_BRACKET:
    case GLFW_KEY_RIGHT_BRACKET: {
      const float step = e.key == GLFW_KEY_LEFT_BRACKET ? -kExposureStep : kExposureStep;
      view_.exposure = std::clamp(view_.exposure + step, -kMaxExposure, kMaxExposure);
      return true;
    }
    case GLFW_KEY_M: {
      // The next mode of the cycle; from a mode outside it (--shading normals), back to lit.
      const auto* const current = std::find(std::begin(kShadingCycle), std::end(kShadingCycle), view_.shading);
      const bool last = current == std::end(kShadingCycle) || current + 1 == std::end(kShadingCycle);
      view_.shading = last ? kShadingCycle[0] : *(current + 1);
      return true;
    }
    case GLFW_KEY_PAGE_DOWN:
    case GLFW_KEY_PAGE_UP: folderStep_ = e.key == GLFW_KEY_PAGE_DOWN ? 1 : -1; return false;
    case GLFW_KEY_H: helpVisible_ = !helpVisible_; return true;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q: quit_ = true; return false;
    default: return false;
  }
}

bool ViewerController::handleControl(const InputEvent& e) {
  if (e.control < 0 || e.control >= kViewerControlCount) return false;
  for (const double value : e.values)
    if (!std::isfinite(value)) return false;  // a recording cannot hold one; a caller might
  const double v = e.values[0];
  const bool on = v != 0;
  switch (static_cast<ViewerControl>(e.control)) {
    case ViewerControl::Orientation: {
      const std::optional<glm::quat> q =
          normalizedRotation(glm::quat(glm::dquat(e.values[0], e.values[1], e.values[2], e.values[3])));
      if (!q) return false;
      setOrientation(*q);
      return true;
    }
    case ViewerControl::JumpToKey:
      if (const std::optional<int> i =
              indexValue(v, 0, static_cast<int>(std::min<std::size_t>(track_.size(), INT32_MAX)))) {
        jumpToKey(static_cast<std::size_t>(*i));
        return true;
      }
      return false;
    case ViewerControl::Animation:
      if (const std::optional<int> i = indexValue(v, -1, animationCount())) {
        selectAnimation(*i);
        return true;
      }
      return false;
    case ViewerControl::AnimationPlaying: playAnimation(on); return true;
    case ViewerControl::AnimationTime: seekAnimation(v); return true;
    case ViewerControl::AnimationSpeed: animation_.speed = std::clamp(v, kMinSpeed, kMaxSpeed); return true;
    case ViewerControl::AnimationLoop: animation_.loop = on; return true;
    case ViewerControl::Camera:
      if (const std::optional<int> i = indexValue(v, -1, cameras_)) {
        view_.camera = *i;
        return true;
      }
      return false;
    case ViewerControl::Scene:
      if (const std::optional<int> i = indexValue(v, 0, scenes_); i && *i != scene_) sceneRequest_ = *i;
      return false;
    case ViewerControl::EnvironmentLight: view_.environmentLight = on; return true;
    case ViewerControl::ToneMap:
      if (const std::optional<int> i = indexValue(v, 0, kToneMapCount)) {
        view_.toneMap = static_cast<ToneMap>(*i);
        return true;
      }
      return false;
    case ViewerControl::Exposure:
      view_.exposure = static_cast<float>(std::clamp(v, double{-kMaxExposure}, double{kMaxExposure}));
      return true;
    case ViewerControl::Shading:
      if (const std::optional<int> i = indexValue(v, 0, kShadingCount)) {
        view_.shading = static_cast<Shading>(*i);
        return true;
      }
      return false;
    case ViewerControl::Background:
      if (const std::optional<int> i = indexValue(v, 0, 2)) {
        view_.backgroundKind = static_cast<BackgroundKind>(*i);
        return true;
      }
      return false;
  }
  return false;
}

// Time passed: the keyframes and the file's animation, each if it plays.
bool ViewerController::handleTick(double seconds) {
  bool changed = false;
  if (playing_ && !track_.empty()) {
    playTime_ += seconds;
    if (!track_.loops() && playTime_ >= track_.endTime()) {
      playTime_ = track_.endTime();
      playing_ = false;  // clamped at the last key
    } else if (track_.loops() && track_.duration() > 0) {
      playTime_ = track_.startTime() + std::fmod(playTime_ - track_.startTime(), track_.duration());
    }
    view_.orientation = track_.sample(playTime_);
    changed = true;
  }
  if (animation_.playing) {
    const double start = animationStart(), end = animationEnd();
    animation_.time += seconds * animation_.speed;
    if (animation_.time >= end && animation_.loop) {
      animation_.time = start + std::fmod(animation_.time - start, end - start);  // playing: end > start
    } else if (animation_.time >= end) {
      animation_.time = end;
      animation_.playing = false;  // held at the last key
    }
    changed = true;
  }
  return changed;
}

}  // namespace quatview
