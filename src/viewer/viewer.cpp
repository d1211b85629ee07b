#include "viewer/viewer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <stdexcept>

#include "core/framing.h"
#include "core/rotation.h"

namespace quatview {

namespace {

static_assert(std::size(kShadingInfo) == kShadingCount && std::size(kToneMapInfo) == kToneMapCount,
              "a name for every value");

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

const char* shadingLabel(Shading shading) { return enumName(kShadingInfo, shading); }
const char* toneMapLabel(ToneMap toneMap) { return enumName(kToneMapInfo, toneMap); }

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

void Playhead::advance(double seconds, double start, double end, bool loop) {
  if (!playing) return;
  time += seconds * speed;
  if (time < end) return;
  if (!loop) {
    time = end;
    playing = false;  // held at the end
  } else if (end > start) {
    time = start + std::fmod(time - start, end - start);
  }
}

ViewerController::ViewerController(const ViewSettings& initial, int width, int height)
    : initial_(initial), view_(initial), width_(width), height_(height) {
  arcball_.setViewport(width, height);
  orbit_.setViewport(width, height);
}

void ViewerController::stopPointer() {
  if (arcball_.dragging()) arcball_.endDrag();
  if (orbit_.dragging()) orbit_.endDrag();
  pointer_ = Pointer::Idle;
}

void ViewerController::stopTurn() { turnHead_.playing = false; }

glm::quat ViewerController::dragTo(glm::vec2 cursor) {
  return orbit_.dragging() ? orbit_.dragTo(cursor) : arcball_.dragTo(cursor);
}

void ViewerController::setRotationMode(RotationMode mode) {
  if (pointer_ == Pointer::Rotating) {
    view_.orientation = dragTo(glm::vec2(cursor_));
    stopPointer();
  }
  rotation_ = mode;
}

void ViewerController::turnToPreset(ViewPreset preset) {
  stopPointer();
  keyframes_.playing = false;
  const glm::quat target = viewPresetOrientation(preset, initial_.upTurn);
  if (view_.orientation == target) {
    stopTurn();
    return;
  }
  turn_ = KeyframeTrack({{0.0, view_.orientation}, {kPresetTurnSeconds, target}});
  turnHead_ = Playhead{};
  turnHead_.playing = true;
}

void ViewerController::setOrientation(const glm::quat& orientation) {
  stopTurn();
  if (pointer_ == Pointer::Rotating) stopPointer();
  view_.orientation = glm::normalize(orientation);
}

void ViewerController::resetFraming() {
  view_.zoom = 1.0f;
  view_.pan = glm::vec2(0.0f);
}

void ViewerController::resetDisplay() {
  stopPointer();
  stopTurn();
  keyframes_.playing = false;  // the keyframes themselves stay
  ViewSettings opened = initial_;
  opened.hiddenNodes = std::move(view_.hiddenNodes);  // the outline's choices are the outline's to reset
  opened.isolatedNode = view_.isolatedNode;
  view_ = std::move(opened);
  resetFraming();
  setRotationMode(openedRotation_);
  helpVisible_ = false;
  outlineVisible_ = false;
}

void ViewerController::setTrack(KeyframeTrack track) {
  track_ = std::move(track);
  keyframes_.playing = false;
  if (!track_.empty()) jumpToKey(0);
}

void ViewerController::jumpToKey(std::size_t index) {
  if (index >= track_.size()) return;
  stopTurn();
  if (pointer_ == Pointer::Rotating) stopPointer();
  keyframes_.playing = false;
  keyframes_.time = track_.keys()[index].time;
  view_.orientation = track_.keys()[index].orientation;
}

void ViewerController::togglePlay() {
  if (track_.empty()) return;
  if (keyframes_.playing) {
    keyframes_.playing = false;
    return;
  }
  if (pointer_ == Pointer::Rotating) stopPointer();
  stopTurn();
  // Playing from the end (or from outside the track) starts again at the first key.
  if (keyframes_.time >= track_.endTime() || keyframes_.time < track_.startTime()) keyframes_.time = track_.startTime();
  keyframes_.playing = true;
  view_.orientation = track_.sample(keyframes_.time);
}

void ViewerController::openModel(const Scene& scene, int animation, int camera, int variant) {
  animations_.clear();
  for (const Animation& a : scene.animations) animations_.emplace_back(a.start, a.end);
  cameras_ = static_cast<int>(scene.cameras.size());
  scenes_ = static_cast<int>(scene.scenes.size());
  scene_ = scene.sceneIndex;
  view_.camera = camera >= 0 && camera < cameras_ ? camera : -1;
  variants_ = static_cast<int>(scene.variants.size());
  view_.variant = variant >= 0 && variant < variants_ ? variant : -1;
  initial_.camera = view_.camera;  // Shift+R comes back to them
  initial_.variant = view_.variant;
  nodes_ = static_cast<int>(scene.nodes.size());
  setNodeChoices({}, -1, -1);
  FileAnimation next;
  next.playhead.speed = animation_.playhead.speed;  // the user's choices outlive the model
  next.loop = animation_.loop;
  animation_ = next;
  selectAnimation(animation);
}

void ViewerController::setNodeChoices(std::vector<int> hidden, int isolated, int framed) {
  const auto valid = [this](int node) { return node >= 0 && node < nodes_; };
  hidden.erase(std::remove_if(hidden.begin(), hidden.end(), [&](int n) { return !valid(n); }), hidden.end());
  std::sort(hidden.begin(), hidden.end());
  hidden.erase(std::unique(hidden.begin(), hidden.end()), hidden.end());
  view_.hiddenNodes = std::move(hidden);
  view_.isolatedNode = valid(isolated) ? isolated : -1;
  framedNode_ = valid(framed) ? framed : -1;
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
  animation_.playhead.time = animationStart();
  animation_.playhead.playing = animationEnd() > animationStart();
}

void ViewerController::playAnimation(bool play) {
  Playhead& head = animation_.playhead;
  if (!play || animationEnd() <= animationStart()) {
    head.playing = false;
    return;
  }
  if (!head.playing && head.time >= animationEnd()) head.time = animationStart();  // again
  head.playing = true;
}

void ViewerController::seekAnimation(double time) {
  animation_.playhead.playing = false;
  animation_.playhead.time = std::clamp(time, animationStart(), animationEnd());
}

bool ViewerController::animating() const {
  return (keyframes_.playing && !track_.empty()) || animation_.playhead.playing || turnHead_.playing;
}

ArcballConstraint ViewerController::heldConstraint() const {
  if (held(HeldKey::X)) return ArcballConstraint::X;
  if (held(HeldKey::Y)) return ArcballConstraint::Y;
  if (held(HeldKey::Z)) return ArcballConstraint::Z;
  if (held(HeldKey::Shift)) return ArcballConstraint::Nearest;
  return ArcballConstraint::None;
}

// Pressing or releasing X, Y, Z or Shift mid-drag continues the drag from where it is, under the new
// constraint, so the model never jumps.
void ViewerController::restartDragIfConstraintChanged() {
  if (pointer_ != Pointer::Rotating || !arcball_.dragging() || heldConstraint() == dragConstraint_) return;
  dragConstraint_ = heldConstraint();
  if (!dragMoved_) {  // still a click: the drag starts from the press under the new constraint
    arcball_.beginDrag(glm::vec2(pressAt_), view_.orientation, dragConstraint_);
    return;
  }
  const glm::vec2 cursor(cursor_);
  view_.orientation = arcball_.dragTo(cursor);
  arcball_.beginDrag(cursor, view_.orientation, dragConstraint_);
}

Handled ViewerController::handle(const InputEvent& e, bool hudWantsMouse, bool hudWantsKeyboard) {
  constexpr Handled kNothing{false, false}, kChanged{true, false}, kMoved{true, true};
  switch (e.type) {
    case InputType::CursorMove: {
      cursor_ = {e.x, e.y};
      switch (pointer_) {
        case Pointer::Rotating:
          // Within the click's slop nothing turns yet, so a click picks what it was pressed on.
          if (!dragMoved_ && glm::length(cursor_ - pressAt_) <= kClickSlop) return kNothing;
          dragMoved_ = true;
          view_.orientation = dragTo(glm::vec2(cursor_));
          return kMoved;
        case Pointer::Panning: {
          // In radii per screen unit: the fitted view spans 2 * 1.05 radii across the smaller side.
          const double scale = 2.0 * kFramingMargin / std::min(width_, height_) / view_.zoom;
          const glm::dvec2 delta = cursor_ - panStart_;
          view_.pan =
              panAtStart_ + glm::vec2(static_cast<float>(-delta.x * scale), static_cast<float>(delta.y * scale));
          return kMoved;
        }
        case Pointer::Idle: return kNothing;
      }
      return kNothing;
    }
    case InputType::MouseButton: return handleButton(e, hudWantsMouse);
    case InputType::Key: {
      const bool down = e.action != ButtonAction::Release;
      switch (e.key) {  // held keys are tracked even while the HUD types, so none stays stuck
        case Key::X: heldKeys_[static_cast<std::size_t>(HeldKey::X)] = down; break;
        case Key::Y: heldKeys_[static_cast<std::size_t>(HeldKey::Y)] = down; break;
        case Key::Z: heldKeys_[static_cast<std::size_t>(HeldKey::Z)] = down; break;
        case Key::LeftShift:
        case Key::RightShift: heldKeys_[static_cast<std::size_t>(HeldKey::Shift)] = down; break;
        default: break;
      }
      restartDragIfConstraintChanged();
      if (e.action != ButtonAction::Press || hudWantsKeyboard) return kNothing;
      return handleKey(e) ? kChanged : kNothing;
    }
    case InputType::Scroll: {
      if (hudWantsMouse || e.y == 0) return kNothing;
      view_.zoom = std::clamp(view_.zoom * std::pow(kZoomStep, static_cast<float>(e.y)), kMinZoom, kMaxZoom);
      return kMoved;
    }
    case InputType::Resize: {
      width_ = e.width;
      height_ = e.height;
      arcball_.setViewport(width_, height_);
      orbit_.setViewport(width_, height_);
      return kChanged;
    }
    case InputType::Drop: dropped_.insert(dropped_.end(), e.paths.begin(), e.paths.end()); return kNothing;
    case InputType::Tick: return handleTick(e.seconds) ? kChanged : kNothing;
    case InputType::Control: return handleControl(e) ? kChanged : kNothing;
  }
  return kNothing;
}

// A left press starts the arcball (not while panning), a right or middle press a pan (not while
// rotating); a release ends them.
Handled ViewerController::handleButton(const InputEvent& e, bool hudWantsMouse) {
  cursor_ = {e.x, e.y};
  const bool press = e.action == ButtonAction::Press;
  if (e.button == MouseButton::Left) {
    if (press && !hudWantsMouse && pointer_ != Pointer::Panning) {
      keyframes_.playing = false;  // a drag takes over from the keyframes (the file's animation plays on)
      stopTurn();
      if (e.mods & kModShift) heldKeys_[static_cast<std::size_t>(HeldKey::Shift)] = true;
      dragConstraint_ = heldConstraint();
      if (rotation_ == RotationMode::Orbit)
        orbit_.beginDrag(glm::vec2(cursor_), view_.orientation, initial_.up);
      else
        arcball_.beginDrag(glm::vec2(cursor_), view_.orientation, dragConstraint_);
      pointer_ = Pointer::Rotating;
      pressAt_ = cursor_;
      dragMoved_ = false;
      return {};
    }
    if (!press && pointer_ == Pointer::Rotating) {
      const bool click = !dragMoved_ && glm::length(cursor_ - pressAt_) <= kClickSlop;
      if (click)
        click_ = pressAt_;
      else
        view_.orientation = dragTo(glm::vec2(cursor_));
      stopPointer();
      return {true, false};
    }
  } else if (e.button == MouseButton::Right || e.button == MouseButton::Middle) {
    if (press && !hudWantsMouse && pointer_ != Pointer::Rotating) {
      pointer_ = Pointer::Panning;
      panStart_ = cursor_;
      panAtStart_ = view_.pan;
    } else if (!press && pointer_ == Pointer::Panning) {
      pointer_ = Pointer::Idle;
    }
  }
  return {};
}

// A key press (not a release or repeat) the HUD did not take: its binding's command.
bool ViewerController::handleKey(const InputEvent& e) {
  const KeyBinding* binding = bindingFor(e.key, e.mods);
  return binding && run(binding->command);
}

// True when the picture may have changed.
bool ViewerController::run(KeyCommand command) {
  switch (command) {
    case KeyCommand::ResetView:
      stopPointer();
      stopTurn();
      view_.orientation = initial_.orientation;
      view_.projection = initial_.projection;
      resetFraming();
      return true;
    case KeyCommand::ResetDisplay: resetDisplay(); return true;
    case KeyCommand::FrameModel:
      resetFraming();
      framedNode_ = -1;
      return true;
    case KeyCommand::ViewFront:
    case KeyCommand::ViewBack:
    case KeyCommand::ViewLeft:
    case KeyCommand::ViewRight:
    case KeyCommand::ViewTop:
    case KeyCommand::ViewBottom:
    case KeyCommand::ViewIso: turnToPreset(presetOf(command)); return true;
    case KeyCommand::RotationMode:
      setRotationMode(rotation_ == RotationMode::Arcball ? RotationMode::Orbit : RotationMode::Arcball);
      return true;
    case KeyCommand::ToggleProjection:
      view_.projection =
          view_.projection == Projection::Perspective ? Projection::Orthographic : Projection::Perspective;
      return true;
    case KeyCommand::Screenshot: requests_.set(static_cast<std::size_t>(Request::Screenshot)); return false;
    case KeyCommand::ScreenshotWithHud:
      requests_.set(static_cast<std::size_t>(Request::ScreenshotWithHud));
      return false;
    case KeyCommand::OpenFile: requests_.set(static_cast<std::size_t>(Request::OpenFile)); return true;
    case KeyCommand::SaveKeyframes: requests_.set(static_cast<std::size_t>(Request::SaveKeyframes)); return false;
    case KeyCommand::AddKeyframe:
      track_.add(track_.empty() ? 0.0 : track_.endTime() + 1.0, view_.orientation);
      keyframes_.time = track_.endTime();
      return true;
    case KeyCommand::RemoveKeyframe:
      if (track_.empty()) return false;
      track_.removeLast();
      keyframes_.playing = keyframes_.playing && !track_.empty();
      return true;
    case KeyCommand::PlayKeyframes: togglePlay(); return true;
    case KeyCommand::LoopKeyframes: track_.setLoop(!track_.loops()); return true;
    case KeyCommand::PlayAnimation: playAnimation(!animation_.playhead.playing); return true;
    case KeyCommand::NextAnimation:
      if (animations_.empty()) return false;
      selectAnimation(animation_.index + 1 < animationCount() ? animation_.index + 1 : -1);
      return true;
    case KeyCommand::AnimationBack: seekAnimation(animation_.playhead.time - kTimeStep); return true;
    case KeyCommand::AnimationOn: seekAnimation(animation_.playhead.time + kTimeStep); return true;
    case KeyCommand::NextCamera:
      if (cameras_ == 0) return false;
      view_.camera = view_.camera + 1 < cameras_ ? view_.camera + 1 : -1;
      return true;
    case KeyCommand::NextVariant:
      if (variants_ == 0) return false;
      view_.variant = view_.variant + 1 < variants_ ? view_.variant + 1 : -1;
      return true;
    case KeyCommand::NextScene:
      if (scenes_ >= 2) sceneRequest_ = (std::max(scene_, 0) + 1) % scenes_;
      return false;
    case KeyCommand::Grid: view_.grid = !view_.grid; return true;
    case KeyCommand::Shadow: view_.shadow = !view_.shadow; return true;
    case KeyCommand::Wireframe: view_.wireframe = !view_.wireframe; return true;
    case KeyCommand::EnvironmentLight: view_.environmentLight = !view_.environmentLight; return true;
    case KeyCommand::Background:
      view_.backgroundKind =
          view_.backgroundKind == BackgroundKind::Color ? BackgroundKind::Environment : BackgroundKind::Color;
      return true;
    case KeyCommand::ToneMap:
      view_.toneMap = static_cast<ToneMap>((static_cast<int>(view_.toneMap) + 1) % kToneMapCount);
      return true;
    case KeyCommand::ExposureDown:
    case KeyCommand::ExposureUp: {
      const float step = command == KeyCommand::ExposureDown ? -kExposureStep : kExposureStep;
      view_.exposure = std::clamp(view_.exposure + step, -kMaxExposure, kMaxExposure);
      return true;
    }
    case KeyCommand::NextShading: {
      // The next mode of the cycle; from a mode outside it (--shading normals), back to lit.
      const auto* const current = std::find(std::begin(kShadingCycle), std::end(kShadingCycle), view_.shading);
      const bool last = current == std::end(kShadingCycle) || current + 1 == std::end(kShadingCycle);
      view_.shading = last ? kShadingCycle[0] : *(current + 1);
      return true;
    }
    case KeyCommand::NextModel: folderStep_ = 1; return false;
    case KeyCommand::PreviousModel: folderStep_ = -1; return false;
    case KeyCommand::Help: helpVisible_ = !helpVisible_; return true;
    case KeyCommand::MeasureMode: selection_.setMeasuring(!selection_.measuring()); return true;
    case KeyCommand::ClearSelection:
      if (selection_.clear()) return true;
      requests_.set(static_cast<std::size_t>(Request::Quit));
      return false;
    case KeyCommand::Outline: outlineVisible_ = !outlineVisible_; return true;
    case KeyCommand::Quit: requests_.set(static_cast<std::size_t>(Request::Quit)); return false;
  }
  return false;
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
    case ViewerControl::AnimationSpeed: animation_.playhead.speed = std::clamp(v, kMinSpeed, kMaxSpeed); return true;
    case ViewerControl::AnimationLoop: animation_.loop = on; return true;
    case ViewerControl::Camera:
      if (const std::optional<int> i = indexValue(v, -1, cameras_)) {
        view_.camera = *i;
        return true;
      }
      return false;
    case ViewerControl::Variant:
      if (const std::optional<int> i = indexValue(v, -1, variants_)) {
        view_.variant = *i;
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
    case ViewerControl::NodeHidden:
      if (const std::optional<int> i = indexValue(v, 0, nodes_)) {
        std::vector<int>& hidden = view_.hiddenNodes;
        const auto at = std::lower_bound(hidden.begin(), hidden.end(), *i);
        const bool was = at != hidden.end() && *at == *i;
        if (e.values[1] != 0 && !was) hidden.insert(at, *i);
        if (e.values[1] == 0 && was) hidden.erase(at);
        return e.values[1] != 0 ? !was : was;
      }
      return false;
    case ViewerControl::IsolatedNode:
      if (const std::optional<int> i = indexValue(v, -1, nodes_)) {
        view_.isolatedNode = *i;
        return true;
      }
      return false;
    case ViewerControl::FramedNode:
      if (const std::optional<int> i = indexValue(v, -1, nodes_)) {
        framedNode_ = *i;
        resetFraming();
        return true;
      }
      return false;
    case ViewerControl::RotationMode:
      if (const std::optional<int> i = indexValue(v, 0, 2)) {
        setRotationMode(static_cast<RotationMode>(*i));
        return true;
      }
      return false;
    case ViewerControl::Pick: pickRequest_ = glm::dvec2(e.values[0], e.values[1]); return true;
  }
  return false;
}

// Time passed: the keyframes and the file's animation, each if it plays.
bool ViewerController::handleTick(double seconds) {
  bool changed = false;
  if (keyframes_.playing && !track_.empty()) {
    keyframes_.advance(seconds, track_.startTime(), track_.endTime(), track_.loops());
    view_.orientation = track_.sample(keyframes_.time);
    changed = true;
  }
  if (animation_.playhead.playing) {
    animation_.playhead.advance(seconds, animationStart(), animationEnd(), animation_.loop);
    changed = true;
  }
  if (turnHead_.playing) {
    // Held at the end, where the track's sample is the preset's key exactly.
    turnHead_.advance(seconds, turn_.startTime(), turn_.endTime(), false);
    view_.orientation = turn_.sample(turnHead_.time);
    changed = true;
  }
  return changed;
}

}  // namespace quatview
