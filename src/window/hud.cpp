#include "window/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "core/rotation.h"
#include "viewer/viewer.h"

namespace quatview {
namespace {

// Copies what ImGui takes as input between ImGuiIO and Hud::Input (the same names).
template <typename From, typename To>
void copyInput(const From& from, To& to) {
  static_assert(sizeof from.MouseDown == sizeof to.MouseDown && sizeof from.KeysDown == sizeof to.KeysDown,
                "ImGui 1.86's input arrays");
  to.MousePos = from.MousePos;
  std::copy(std::begin(from.MouseDown), std::end(from.MouseDown), to.MouseDown);
  std::copy(std::begin(from.KeysDown), std::end(from.KeysDown), to.KeysDown);
  to.KeyCtrl = from.KeyCtrl;
  to.KeyShift = from.KeyShift;
  to.KeyAlt = from.KeyAlt;
  to.KeySuper = from.KeySuper;
}

}  // namespace

Hud::Hud(GLFWwindow* window) : window_(window) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini litter in the working folder
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  copyInput(io, shownInput_);  // ImGui's start: no button down, the pointer nowhere
}

Hud::~Hud() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void Hud::setScale(float scale) {
  if (scale == scale_) return;
  const bool rebuild = scale_ != 0;  // the first font is uploaded with the backend's other objects
  scale_ = scale;
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;  // ImGui's own font, rasterised at the scaled size (sharp, unlike FontGlobalScale)
  font.SizePixels = std::round(13.0f * scale);
  io.Fonts->AddFontDefault(&font);
  ImGuiStyle style;
  ImGui::StyleColorsDark(&style);
  style.ScaleAllSizes(scale);
  ImGui::GetStyle() = style;
  if (rebuild) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
  }
}

// A panel in its corner (top left or top right), inside the window. Beside the framed disc it is as wide
// as the strip there; where there is no room it opens collapsed, once (a click opens it over the model).
bool Hud::beginPanel(const char* name, PanelPlace place) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 10 * scale_;
  const bool right = place == PanelPlace::TopRight;
  // 20 font sizes hold the longest unwrapped line (34 characters of ImGui's font).
  const float width = stripPanelWidth(display.x, display.y, margin, 20 * ImGui::GetFontSize());
  // Room for the gizmo below a panel on the right.
  const float below = right ? 2 * gizmoPlace(display.x, display.y, scale_).extent + margin : 0.0f;
  const float maxHeight = std::max(ImGui::GetFrameHeight(), display.y - 2 * margin - below);
  ImGui::SetNextWindowPos(ImVec2(right ? display.x - margin : margin, margin), ImGuiCond_Always,
                          ImVec2(right ? 1.0f : 0.0f, 0.0f));
  panelWidth_ = width;
  const auto known = collapsed_.find(name);
  if (width > 0) {
    if (displayChanged_) ImGui::SetNextWindowCollapsed(false, ImGuiCond_Always);  // room again: open
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, maxHeight));
  } else if (displayChanged_ || known == collapsed_.end() || known->second) {
    // Collapsed (at first, still, or again when the window changed: a panel opened over the model
    // by a click does not stay open over it after a resize): a title bar only as wide as its title.
    ImGui::SetNextWindowCollapsed(true, displayChanged_ ? ImGuiCond_Always : ImGuiCond_Once);
    const float title = ImGui::CalcTextSize(name).x + 2 * ImGui::GetFontSize() + 2 * ImGui::GetStyle().FramePadding.x;
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(title, maxHeight));
  } else {
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(1.0f, display.x - 2 * margin), maxHeight));
  }
  ImGui::SetNextWindowBgAlpha(0.75f);
  return ImGui::Begin(
      name, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoMove);
}

// A field's width: `fonts` font sizes, within a panel of fixed width less `labelFonts` for its label. (A
// panel that sizes itself to its content keeps fixed widths: widths from its own size would shrink it.)
float Hud::fieldWidth(float fonts, float labelFonts) const {
  const float font = ImGui::GetFontSize();
  if (panelWidth_ <= 0) return fonts * font;
  return std::max(4 * font, std::min(fonts * font, ImGui::GetContentRegionAvail().x - labelFonts * font));
}

void Hud::endPanel(const char* name) {
  const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  layout_.panels.push_back({name, {pos.x, pos.y, size.x, size.y}, ImGui::IsWindowCollapsed()});
  collapsed_[name] = ImGui::IsWindowCollapsed();
  ImGui::End();
}

bool Hud::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool Hud::wantsKeyboard() const {
  return ImGui::GetIO().WantTextInput || quaternionDraft_.editing() || axisAngleDraft_.editing() || files_.visible();
}

namespace {

// What the file browser chose, as the window's drop of that file.
InputEvent dropEvent(const std::string& path) {
  InputEvent e;
  e.type = InputType::Drop;
  e.paths = {path};
  return e;
}

// A typed character as UTF-8.
std::string utf8(unsigned c) {
  std::string out;
  if (c < 0x80) {
    out += static_cast<char>(c);
  } else if (c < 0x800) {
    out += static_cast<char>(0xC0 | (c >> 6));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += static_cast<char>(0xE0 | (c >> 12));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (c >> 18));
    out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (c & 0x3F));
  }
  return out;
}

}  // namespace

void Hud::editDrafts(const std::vector<TypedKey>& typed, HudActions& actions) {
  for (const TypedKey& t : typed) {
    OrientationDraft* draft = quaternionDraft_.editing()  ? &quaternionDraft_
                              : axisAngleDraft_.editing() ? &axisAngleDraft_
                                                          : nullptr;
    if (!draft) return;  // keys after the draft ended are the viewer's (it had them too)
    actions.settle = true;
    if (t.codepoint != 0) {
      draft->type(utf8(t.codepoint));
      continue;
    }
    const bool control = (t.mods & GLFW_MOD_CONTROL) != 0;
    switch (t.key) {
      case GLFW_KEY_TAB:
        if (t.mods & GLFW_MOD_SHIFT)
          draft->previous();
        else
          draft->next();
        break;
      case GLFW_KEY_ENTER:
      case GLFW_KEY_KP_ENTER:
        if (const std::optional<glm::quat> q = draft->apply()) actions.events.push_back(orientationEvent(*q));
        break;
      case GLFW_KEY_BACKSPACE: draft->backspace(); break;
      case GLFW_KEY_ESCAPE: draft->cancel(); break;
      case GLFW_KEY_A:
        if (control) draft->selectAll();
        break;
      case GLFW_KEY_V:
        if (const char* clip = control ? glfwGetClipboardString(window_) : nullptr) draft->type(clip);
        break;
      default: break;
    }
  }
}

// One typed orientation's row: four fields as wide as ImGui's InputFloat4 makes them, then the label. A
// click on a field focuses it (the other row's draft ends); the focused one is framed, its text selected
// or followed by a caret.
void Hud::drawDraft(OrientationDraft& draft, OrientationDraft& other, const char* label, bool& clickedField) {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float spacing = style.ItemInnerSpacing.x;
  const float total = ImGui::CalcItemWidth();
  const float width =
      std::max(1.0f, std::floor((total - spacing * (OrientationDraft::kFields - 1)) / OrientationDraft::kFields));
  const TypedOrientation state = draft.result();
  ImGui::PushID(label);
  for (int i = 0; i < OrientationDraft::kFields; ++i) {
    if (i > 0) ImGui::SameLine(0, spacing);
    const float w = i + 1 < OrientationDraft::kFields ? width : std::max(1.0f, total - (width + spacing) * 3);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 size(w, ImGui::GetFrameHeight());
    ImGui::PushID(i);
    if (ImGui::InvisibleButton("field", size)) {
      other.cancel();
      draft.focus(i);
    }
    clickedField |= ImGui::IsItemHovered();
    ImGui::PopID();
    const bool focused = draft.focused() == i;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec2 end(origin.x + size.x, origin.y + size.y);
    draw->AddRectFilled(origin, end, ImGui::GetColorU32(focused ? ImGuiCol_FrameBgActive : ImGuiCol_FrameBg),
                        style.FrameRounding);
    if (focused) draw->AddRect(origin, end, ImGui::GetColorU32(ImGuiCol_NavHighlight), style.FrameRounding);
    const std::string& text = draft.field(i);
    const ImVec2 textSize = ImGui::CalcTextSize(text.c_str());
    const ImVec2 at(origin.x + style.FramePadding.x, origin.y + style.FramePadding.y);
    if (focused && draft.selected())
      draw->AddRectFilled(at, ImVec2(at.x + textSize.x, at.y + textSize.y),
                          ImGui::GetColorU32(ImGuiCol_TextSelectedBg));
    const bool bad = draft.editing() && !state.rotation;
    draw->PushClipRect(origin, end, true);
    draw->AddText(at, bad ? IM_COL32(255, 115, 100, 255) : ImGui::GetColorU32(ImGuiCol_Text), text.c_str());
    if (focused && !draft.selected())
      draw->AddLine(ImVec2(at.x + textSize.x + 1, at.y), ImVec2(at.x + textSize.x + 1, at.y + textSize.y),
                    ImGui::GetColorU32(ImGuiCol_Text));
    draw->PopClipRect();
  }
  ImGui::SameLine(0, spacing);
  ImGui::TextUnformatted(label);
  ImGui::PopID();
}

namespace {

// The key nearest to `time` (the track is not empty): a binary search, O(log n).
std::size_t nearestKey(const KeyframeTrack& track, double time) {
  const std::vector<Keyframe>& keys = track.keys();
  const auto later =
      std::lower_bound(keys.begin(), keys.end(), time, [](const Keyframe& key, double t) { return key.time < t; });
  if (later == keys.begin()) return 0;
  if (later == keys.end()) return keys.size() - 1;
  const std::size_t i = static_cast<std::size_t>(later - keys.begin());
  return time - keys[i - 1].time <= keys[i].time - time ? i - 1 : i;
}

}  // namespace

// The keys as a list and a time line with the play head; a click on either jumps to that key. The cost
// per frame does not grow with the number of keys (only the visible rows of the list are made, and the
// time line draws one marker per few pixels that holds a key), so adding keys one by one stays linear.
void Hud::drawKeyframes(const HudModel& model, HudActions& actions) {
  const KeyframeTrack& track = model.track;
  if (!beginPanel("keyframes", PanelPlace::TopRight)) {
    endPanel("keyframes");
    return;
  }
  ImGui::Text("%zu keys, %.2f s, %s%s   t = %.2f s %s", track.size(), track.duration(),
              track.interpolation() == Interpolation::Squad ? "squad" : "slerp", track.loops() ? ", loop" : "",
              model.keyframes.time, model.keyframes.playing ? "(playing)" : "");
  // Time line: markers at the keys, the play head as a line.
  const float width = std::min(ImGui::GetFontSize() * 24, ImGui::GetContentRegionAvail().x),
              height = ImGui::GetFontSize() * 1.4f;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + height), IM_COL32(60, 60, 70, 255), 3.0f);
  const double span = track.duration() > 0 ? track.duration() : 1.0;
  const float inner = width - 12;
  const auto xOf = [&](double t) { return origin.x + 6 + static_cast<float>((t - track.startTime()) / span) * inner; };
  const auto timeOf = [&](float x) {
    return track.startTime() + static_cast<double>((x - origin.x - 6) / inner) * span;
  };
  if (ImGui::InvisibleButton("timeline", ImVec2(width, height)))
    actions.events.push_back(controlEvent(ViewerControl::JumpToKey,
                                          static_cast<double>(nearestKey(track, timeOf(ImGui::GetIO().MousePos.x)))));
  const std::optional<std::size_t> hovered =
      ImGui::IsItemHovered() ? std::optional<std::size_t>(nearestKey(track, timeOf(ImGui::GetIO().MousePos.x)))
                             : std::nullopt;
  const auto marker = [&](float x, bool highlight) {
    draw->AddRectFilled(ImVec2(x - 3, origin.y + 3), ImVec2(x + 3, origin.y + height - 3),
                        highlight ? IM_COL32(255, 220, 120, 255) : IM_COL32(230, 180, 60, 255));
  };
  // One marker per 3-pixel slot that holds a key (found by binary search): at most width / 3 markers.
  constexpr float kSlot = 3.0f;
  const std::vector<Keyframe>& keys = track.keys();
  for (float x = 0; x <= inner; x += kSlot) {
    const auto first = std::lower_bound(keys.begin(), keys.end(), timeOf(origin.x + 6 + x - kSlot / 2),
                                        [](const Keyframe& key, double t) { return key.time < t; });
    if (first != keys.end() && xOf(first->time) < origin.x + 6 + x + kSlot / 2) marker(xOf(first->time), false);
  }
  if (hovered) marker(xOf(keys[*hovered].time), true);
  const float head = xOf(std::clamp(model.keyframes.time, track.startTime(), track.endTime()));
  draw->AddLine(ImVec2(head, origin.y), ImVec2(head, origin.y + height), IM_COL32(120, 200, 255, 255), 2.0f);
  // The list: a scrolling child of at most 8 rows (fewer when the window is short); only the rows in view
  // are made (ImGuiListClipper).
  const float row = ImGui::GetTextLineHeightWithSpacing();
  const float room = ImGui::GetIO().DisplaySize.y - ImGui::GetCursorScreenPos().y -
                     2 * gizmoPlace(0, 0, scale_).extent - 4 * ImGui::GetStyle().WindowPadding.y;
  const int rows =
      std::max(1, std::min(static_cast<int>(std::min<std::size_t>(track.size(), 8)), static_cast<int>(room / row)));
  ImGui::BeginChild("keys", ImVec2(width, static_cast<float>(rows) * row + ImGui::GetStyle().WindowPadding.y), false,
                    ImGuiWindowFlags_HorizontalScrollbar);
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(std::min<std::size_t>(track.size(), static_cast<std::size_t>(INT32_MAX))), row);
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const Keyframe& k = keys[static_cast<std::size_t>(i)];
      char label[128];
      std::snprintf(label, sizeof label, "%2d %6.2f s  %+.4f %+.4f %+.4f %+.4f", i, k.time, k.orientation.w,
                    k.orientation.x, k.orientation.y, k.orientation.z);
      if (ImGui::Selectable(label)) actions.events.push_back(controlEvent(ViewerControl::JumpToKey, i));
    }
  }
  ImGui::EndChild();
  endPanel("keyframes");
}

namespace {

// "3: walk" (or "3" for an unnamed item).
std::string itemLabel(int index, const std::string& name) {
  return std::to_string(index) + (name.empty() ? "" : ": " + name);
}

// A combo over `count` items labelled by `label(i)` plus, when `noneLabel` is set, a first item -1;
// the chosen index as a Control event when it changed.
template <typename Label>
void indexCombo(const char* title, int current, int count, const char* noneLabel, Label label, ViewerControl control,
                HudActions& actions) {
  const std::string preview = current < 0 ? std::string(noneLabel ? noneLabel : "") : label(current);
  if (!ImGui::BeginCombo(title, preview.c_str())) return;
  for (int i = noneLabel ? -1 : 0; i < count; ++i) {
    const std::string text = i < 0 ? std::string(noneLabel) : label(i);
    if (ImGui::Selectable(text.c_str(), i == current) && i != current)
      actions.events.push_back(controlEvent(control, i));
  }
  ImGui::EndCombo();
}

}  // namespace

// The file's animation: which one, play/pause, a time slider that scrubs, speed and loop.
void Hud::drawAnimation(const HudModel& model, HudActions& actions) {
  const Scene& scene = model.scene;
  if (scene.animations.empty()) return;
  if (!ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen)) return;
  const FileAnimation& a = model.animation;
  const Playhead& head = a.playhead;
  ImGui::PushItemWidth(fieldWidth(16, 9.5f));
  const auto name = [&](int i) { return itemLabel(i, scene.animations[static_cast<std::size_t>(i)].name); };
  indexCombo("animation (N)", a.index, static_cast<int>(scene.animations.size()), "none (rest pose)", name,
             ViewerControl::Animation, actions);
  if (a.index >= 0) {
    const Animation& played = scene.animations[static_cast<std::size_t>(a.index)];
    if (ImGui::Button(head.playing ? "pause (P)" : "play (P)"))
      actions.events.push_back(controlEvent(ViewerControl::AnimationPlaying, head.playing ? 0 : 1));
    ImGui::SameLine();
    bool loop = a.loop;
    if (ImGui::Checkbox("loop", &loop)) actions.events.push_back(controlEvent(ViewerControl::AnimationLoop, loop));
    ImGui::SameLine();
    ImGui::Text("   t = %.2f s (%.2f-%.2f s)", head.time, static_cast<double>(played.start),
                static_cast<double>(played.end));
    double time = head.time;
    const double start = played.start, end = played.end;
    if (ImGui::SliderScalar("time", ImGuiDataType_Double, &time, &start, &end, "%.3f s"))
      actions.events.push_back(controlEvent(ViewerControl::AnimationTime, time));
    double speed = head.speed;
    if (ImGui::SliderScalar("speed", ImGuiDataType_Double, &speed, &kMinSpeed, &kMaxSpeed, "%.2fx",
                            ImGuiSliderFlags_Logarithmic))
      actions.events.push_back(controlEvent(ViewerControl::AnimationSpeed, speed));
  }
  ImGui::PopItemWidth();
}

void Hud::drawCamerasAndScenes(const HudModel& model, HudActions& actions) {
  const Scene& scene = model.scene;
  if (scene.cameras.empty() && scene.scenes.size() < 2 && scene.variants.empty()) return;
  if (!ImGui::CollapsingHeader("Cameras, variants and scenes")) return;
  ImGui::PushItemWidth(fieldWidth(16, 9.5f));
  if (!scene.cameras.empty()) {
    const auto name = [&](int i) { return itemLabel(i, scene.cameras[static_cast<std::size_t>(i)].name); };
    indexCombo("camera (C)", model.view.camera, static_cast<int>(scene.cameras.size()), "framing camera", name,
               ViewerControl::Camera, actions);
  }
  if (!scene.variants.empty()) {
    const auto name = [&](int i) { return itemLabel(i, scene.variants[static_cast<std::size_t>(i)].name); };
    indexCombo("variant (V)", model.view.variant, static_cast<int>(scene.variants.size()), "own materials", name,
               ViewerControl::Variant, actions);
  }
  if (scene.scenes.size() >= 2) {
    const auto name = [&](int i) { return itemLabel(i, scene.scenes[static_cast<std::size_t>(i)].name); };
    indexCombo("scene (Shift+G)", scene.sceneIndex, static_cast<int>(scene.scenes.size()), nullptr, name,
               ViewerControl::Scene, actions);
  }
  ImGui::PopItemWidth();
}

// The light and the look: image light, tone mapper, exposure, shading mode, background.
void Hud::drawLight(const HudModel& model, HudActions& actions) {
  if (!ImGui::CollapsingHeader("Light")) return;
  const ViewSettings& view = model.view;
  ImGui::PushItemWidth(fieldWidth(16, 9.5f));
  bool environment = view.environmentLight;
  if (!model.environmentLoaded) {
    ImGui::TextDisabled("no image light (--environment none)");
  } else if (ImGui::Checkbox("image-based light (E)", &environment)) {
    actions.events.push_back(controlEvent(ViewerControl::EnvironmentLight, environment));
  }
  indexCombo(
      "tone map (T)", static_cast<int>(view.toneMap), kToneMapCount, nullptr,
      [](int i) { return std::string(toneMapLabel(static_cast<ToneMap>(i))); }, ViewerControl::ToneMap, actions);
  float exposure = view.exposure;
  if (ImGui::SliderFloat("exposure EV ([ ])", &exposure, -kMaxExposure, kMaxExposure, "%.2f"))
    actions.events.push_back(controlEvent(ViewerControl::Exposure, exposure));
  // Every mode but coordinates (a measuring pass, not a picture: quatview render --shading coordinates).
  const std::string current = shadingLabel(view.shading);
  if (ImGui::BeginCombo("shading (M)", current.c_str())) {
    for (int i = 0; i < kShadingCount; ++i) {
      const auto mode = static_cast<Shading>(i);
      if (mode == Shading::Coordinates) continue;
      if (ImGui::Selectable(shadingLabel(mode), mode == view.shading) && mode != view.shading)
        actions.events.push_back(controlEvent(ViewerControl::Shading, i));
    }
    ImGui::EndCombo();
  }
  indexCombo(
      "background (B)", static_cast<int>(view.backgroundKind), 2, nullptr,
      [](int i) { return std::string(i == 0 ? "colour" : "blurred environment"); }, ViewerControl::Background, actions);
  ImGui::PopItemWidth();
}

// The main panel's content: the model, the orientation, the self-check, typed orientations, the sections.
void Hud::drawStats(const HudModel& model, HudActions& actions) {
  const glm::quat& orientation = model.orientation;
  ImGui::Text("%s", model.modelName.c_str());
  ImGui::Text("%zu triangles", model.triangles);
  ImGui::TextUnformatted(model.frameTimes.c_str());
  ImGui::Separator();
  const AxisAngle aa = toAxisAngle(orientation);
  // Lines short enough for a panel beside the disc (34 characters); longer ones wrap at its edge.
  ImGui::PushTextWrapPos(0.0f);
  ImGui::Text("q  %+.4f %+.4f %+.4f %+.4f", orientation.w, orientation.x, orientation.y, orientation.z);
  ImGui::Text("axis  %+.4f %+.4f %+.4f", aa.axis.x, aa.axis.y, aa.axis.z);
  ImGui::Text("angle %.3f deg", glm::degrees(aa.radians));
  const SelfCheck& check = model.selfCheck;
  if (check.paused) {
    ImGui::TextDisabled("from pixels: measured at the rest pose only (N to none)");
  } else if (check.recovered) {
    // The live self-check: what the pixels say, against what the arcball holds.
    const glm::quat& r = *check.recovered;
    ImGui::TextDisabled("from the pixels (Horn's method):");
    ImGui::Text("q  %+.4f %+.4f %+.4f %+.4f", r.w, r.x, r.y, r.z);
    const bool good = check.errorDegrees <= 0.05;
    ImGui::TextColored(good ? ImVec4(0.5f, 0.9f, 0.5f, 1.0f) : ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "difference %.5f deg",
                       check.errorDegrees);
  }
  if (model.rotation == RotationMode::Orbit) ImGui::TextDisabled("drag: orbit about the up axis (A)");
  if (model.constraintAxis != glm::vec3(0.0f))
    ImGui::Text("constrained to view axis %+.0f %+.0f %+.0f", model.constraintAxis.x, model.constraintAxis.y,
                model.constraintAxis.z);
  ImGui::PopTextWrapPos();  // (the fields' labels never wrap)
  ImGui::Separator();
  // The fields follow the model until one is clicked; then they are a draft that Enter or Apply applies.
  quaternionDraft_.follow(orientation);
  axisAngleDraft_.follow(orientation);
  ImGui::PushItemWidth(fieldWidth(22, 5.5f));
  bool clickedField = false;
  drawDraft(quaternionDraft_, axisAngleDraft_, "w x y z", clickedField);
  drawDraft(axisAngleDraft_, quaternionDraft_, "axis, deg", clickedField);
  ImGui::PopItemWidth();
  OrientationDraft* editing = quaternionDraft_.editing()  ? &quaternionDraft_
                              : axisAngleDraft_.editing() ? &axisAngleDraft_
                                                          : nullptr;
  ImGui::PushTextWrapPos(0.0f);
  if (editing) {
    // A draft that is no rotation is shown, never applied (and never ends the viewer).
    const TypedOrientation state = editing->result();
    ImGui::BeginDisabled(!state.rotation);
    const bool apply = ImGui::Button("Apply");
    clickedField |= ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled);
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (!state.rotation)
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", state.error.c_str());
    else
      ImGui::TextDisabled("Enter or Apply: all four at once; Tab: the next field");
    if (apply)
      if (const std::optional<glm::quat> q = editing->apply()) actions.events.push_back(orientationEvent(*q));
  } else {
    ImGui::TextDisabled("Click a field to type.  H: help");
  }
  ImGui::PopTextWrapPos();
  // A click anywhere else ends the draft (the fields follow the model again).
  if (!clickedField &&
      (ImGui::IsMouseClicked(ImGuiMouseButton_Left) || ImGui::IsMouseClicked(ImGuiMouseButton_Right))) {
    quaternionDraft_.cancel();
    axisAngleDraft_.cancel();
  }
  drawWarnings(model);
  drawAnimation(model, actions);
  drawCamerasAndScenes(model, actions);
  drawLight(model, actions);
}

// The file's warnings (an extension drawn without, a validator finding), as standard error has them.
void Hud::drawWarnings(const HudModel& model) {
  if (model.warnings.empty()) return;
  const std::string title = "Warnings (" + std::to_string(model.warnings.size()) + ")###warnings";
  if (!ImGui::CollapsingHeader(title.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::PushTextWrapPos(0.0f);
  for (const std::string& w : model.warnings) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "%s", w.c_str());
  ImGui::PopTextWrapPos();
}

// The modes not at their default, one a line, and the notice of a change above them, in the bottom-left
// corner (the gizmo has the right one); no input, no title.
void Hud::drawModes(const HudModel& model) {
  if (model.modes.empty() && model.notice.empty()) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 10 * scale_;
  ImGui::SetNextWindowPos(ImVec2(margin, display.y - margin), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(1.0f, display.x / 2 - margin), display.y / 2));
  ImGui::SetNextWindowBgAlpha(0.6f);
  ImGui::Begin("modes", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoInputs |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoMove);
  if (!model.notice.empty()) ImGui::TextUnformatted(model.notice.c_str());
  for (const std::string& m : model.modes) ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", m.c_str());
  endPanel("modes");
}

// The help overlay at the right, its lines wrapped to its width (hud_layout.h: the scene is shown
// scaled beside it, whole).
void Hud::drawHelp() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 10 * scale_;
  const float width = helpPanelWidth(display.x, ImGui::GetFontSize(), margin);
  ImGui::SetNextWindowPos(ImVec2(display.x - margin, margin), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(width, std::max(1.0f, display.y - 2 * margin)), ImGuiCond_Always);
  ImGui::Begin("controls", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(kViewerControls);
  ImGui::PopTextWrapPos();
  endPanel("controls");
}

// The axes gizmo in the bottom-right corner: the model's x (red), y (green) and z (blue) axes turned by
// its orientation, back to front, on a dark disc.
void Hud::drawGizmo(const glm::quat& orientation) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const GizmoPlace place = gizmoPlace(display.x, display.y, scale_);
  layout_.gizmoShown = true;
  layout_.gizmo = place;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  const ImVec2 centre(place.centreX, place.centreY);
  draw->AddCircleFilled(centre, place.extent, IM_COL32(20, 20, 24, 190), 32);
  static constexpr ImU32 kColours[3] = {IM_COL32(235, 60, 60, 255), IM_COL32(60, 205, 60, 255),
                                        IM_COL32(70, 120, 255, 255)};
  static constexpr const char* kNames[3] = {"X", "Y", "Z"};
  for (const GizmoAxis& axis : gizmoAxes(orientation, place)) {
    const ImU32 colour = kColours[axis.axis];
    const ImVec2 tip(axis.endX, axis.endY);
    draw->AddLine(centre, tip, colour, 3 * scale_);
    draw->AddCircleFilled(tip, 3 * scale_, colour);
    // The label just beyond the tip, outward from the centre.
    const float dx = tip.x - centre.x, dy = tip.y - centre.y, length = std::max(1.0f, std::hypot(dx, dy));
    const ImVec2 text = ImGui::CalcTextSize(kNames[axis.axis]);
    const float out = 0.6f * ImGui::GetFontSize();
    draw->AddText(ImVec2(tip.x + dx / length * out - text.x / 2, tip.y + dy / length * out - text.y / 2), colour,
                  kNames[axis.axis]);
  }
}

// One ImGui frame's panels (between NewFrame and Render or EndFrame).
void Hud::build(const HudModel& model, HudActions& actions) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  layout_ = HudLayout{};
  layout_.displayWidth = display.x;
  layout_.displayHeight = display.y;
  // While the help is shown it has the window's right and the scene its left: the panels wait.
  const bool panels = model.showStats && !model.showHelp;
  if (panels) {
    if (beginPanel("quatview", PanelPlace::TopLeft)) drawStats(model, actions);
    endPanel("quatview");
    drawGizmo(model.orientation);
  }
  if (model.showStats) drawModes(model);
  if (!model.error.empty()) {
    const float margin = 10 * scale_;
    ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y - margin), ImGuiCond_Always, ImVec2(0.5f, 1.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(0, 0), ImVec2(std::max(1.0f, display.x - 2 * margin), display.y));
    ImGui::Begin("error", nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar);
    ImGui::PushTextWrapPos(std::max(1.0f, display.x - 4 * margin));
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", model.error.c_str());
    ImGui::PopTextWrapPos();
    endPanel("error");
  }
  if (model.showHelp) drawHelp();
  if (const std::optional<std::string> chosen = files_.draw(scale_)) actions.events.push_back(dropEvent(*chosen));
  if (panels && !model.track.empty()) drawKeyframes(model, actions);
  // What it said, for --hud-layout.
  if (model.showStats) {
    layout_.said = model.frameTimes;
    std::string modes;
    for (const std::string& m : model.modes) modes += (modes.empty() ? "" : ", ") + m;
    if (!modes.empty()) layout_.said += " | modes: " + modes;
    if (!model.notice.empty()) layout_.said += " | notice: " + model.notice;
    if (!model.warnings.empty()) layout_.said += " | warnings: " + std::to_string(model.warnings.size());
  }
  if (!model.showHelp) {  // beside the help, the scene alone
    if (beginSelectionPanel(model.selection, scale_)) endPanel("selection");
    drawMeasurement(model.selection, scale_);
  }
  if (model.outline && !model.showHelp) {
    if (beginPanel("outline", PanelPlace::TopRight))
      outline_.draw(model.scene, *model.outline, model.view, model.framedNode, model.selectedNode, actions.events);
    endPanel("outline");
  }
  if (files_.visible()) layout_.said += " | " + files_.describe();
  if (!model.error.empty()) layout_.said += " | error: " + model.error;
}

HudActions Hud::draw(const HudModel& model, const std::vector<TypedKey>& typed) {
  setScale(model.scale);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGuiIO& io = ImGui::GetIO();
  // While a typed orientation is edited its Tab is the draft's (editDrafts): ImGui's own would focus
  // another widget of the panel.
  if (quaternionDraft_.editing() || axisAngleDraft_.editing()) io.KeysDown[GLFW_KEY_TAB] = false;
  // ImGui sizes a window from what it held the frame before, and hides a new one for a frame: when the
  // panels shown, opened or closed, or the display change, a layout pass first (built, not drawn), so
  // that the frame shown (the very first one too) has every panel at its size.
  const ImVec2 display = io.DisplaySize;
  displayChanged_ = display.x != lastDisplay_.x || display.y != lastDisplay_.y;
  lastDisplay_ = display;
  char panels[96];
  std::snprintf(panels, sizeof panels, "%d%d%d%d%d%d%d %.0fx%.0f %g", files_.visible(), model.showStats,
                !model.error.empty(), model.showHelp, !model.track.empty(), model.selection.shown(),
                model.outline != nullptr, static_cast<double>(display.x), static_cast<double>(display.y),
                static_cast<double>(scale_));
  std::string shown = panels;
  for (const auto& [name, collapsed] : collapsed_) shown += collapsed ? 'c' : 'o';  // a panel opened or closed
  // Panels that size themselves to their text: a change of it is laid out first too.
  shown += "|" + model.notice + "|" + std::to_string(model.warnings.size());
  for (const std::string& m : model.modes) shown += "|" + m;
  if (shown != shownPanels_) {
    shownPanels_ = shown;
    // The layout pass sees the input the last frame shown saw (no new click, key, character or
    // scroll), so it acts on nothing: what it builds is discarded, and this frame's input goes to the
    // frame shown, once.
    Input input;
    copyInput(io, input);
    ImVector<ImWchar> characters;
    characters.swap(io.InputQueueCharacters);
    const float wheel = io.MouseWheel, wheelH = io.MouseWheelH;
    io.MouseWheel = io.MouseWheelH = 0;
    copyInput(shownInput_, io);
    ImGui::NewFrame();
    HudActions discarded;
    build(model, discarded);
    ImGui::EndFrame();
    copyInput(input, io);
    io.InputQueueCharacters.swap(characters);
    io.MouseWheel = wheel;
    io.MouseWheelH = wheelH;
  }
  copyInput(io, shownInput_);
  ImGui::NewFrame();
  HudActions actions;
  if (files_.visible()) {
    actions.settle = !typed.empty();
    if (const std::optional<std::string> chosen = files_.type(typed)) actions.events.push_back(dropEvent(*chosen));
  } else {
    editDrafts(typed, actions);
  }
  // Draw one more frame when ImGui saw a click or a key in this one (see HudActions::settle).
  for (int b = 0; b < IM_ARRAYSIZE(io.MouseDown); ++b) actions.settle |= io.MouseClicked[b] || io.MouseReleased[b];
  for (const float held : io.KeysDownDuration) actions.settle |= held == 0.0f;  // pressed this frame
  actions.settle |= !io.InputQueueCharacters.empty();
  build(model, actions);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return actions;
}

}  // namespace quatview
