#include "viewer/hud_status.h"

#include <cstdio>

#include "viewer/viewer.h"

namespace quatview {

std::vector<ModeState> modeStates(const ViewSettings& view, RotationMode rotation, bool environmentLoaded) {
  const ViewSettings defaults;
  char exposure[32];
  std::snprintf(exposure, sizeof exposure, "%+.1f EV", static_cast<double>(view.exposure));
  const auto indexOr = [](int i, const char* none) { return i < 0 ? std::string(none) : std::to_string(i); };
  const char* background = view.backgroundKind == BackgroundKind::Color         ? "colour"
                           : view.backgroundKind == BackgroundKind::Environment ? "blurred environment"
                                                                                : "none";
  std::vector<ModeState> states = {
      {"shading", shadingLabel(view.shading), view.shading == defaults.shading, KeyCommand::NextShading},
      {"tone map", toneMapLabel(view.toneMap), view.toneMap == defaults.toneMap, KeyCommand::ToneMap},
      {"exposure", exposure, view.exposure == defaults.exposure, KeyCommand::ExposureUp},
      {"background", background, view.backgroundKind == defaults.backgroundKind, KeyCommand::Background},
      {"projection", view.projection == Projection::Orthographic ? "orthographic" : "perspective",
       view.projection == defaults.projection, KeyCommand::ToggleProjection},
      {"wireframe", view.wireframe ? "on" : "off", view.wireframe == defaults.wireframe, KeyCommand::Wireframe},
      {"grid", view.grid ? "on" : "off", view.grid == defaults.grid, KeyCommand::Grid},
      {"shadow", view.shadow ? "on" : "off", view.shadow == defaults.shadow, KeyCommand::Shadow},
      {"camera", indexOr(view.camera, "framing"), view.camera == defaults.camera, KeyCommand::NextCamera},
      {"variant", indexOr(view.variant, "own materials"), view.variant == defaults.variant, KeyCommand::NextVariant},
      {"drag", rotation == RotationMode::Orbit ? "orbit" : "arcball", rotation == RotationMode::Arcball,
       KeyCommand::RotationMode},
  };
  if (environmentLoaded)
    states.insert(states.begin() + 2,
                  ModeState{"image light", view.environmentLight ? "on" : "off",
                            view.environmentLight == defaults.environmentLight, KeyCommand::EnvironmentLight});
  return states;
}

std::vector<std::string> switchedModes(const std::vector<ModeState>& states) {
  std::vector<std::string> lines;
  for (const ModeState& s : states)
    if (!s.isDefault) lines.push_back(std::string(s.mode) + ": " + s.value + " (" + commandKeyLabel(s.key) + ")");
  return lines;
}

std::optional<std::string> modeNotice(const std::vector<ModeState>& before, const std::vector<ModeState>& after) {
  std::string notice;
  for (const ModeState& now : after) {
    const ModeState* was = nullptr;
    for (const ModeState& b : before)
      if (std::string(b.mode) == now.mode) was = &b;
    if (!was || was->value == now.value) continue;
    if (!notice.empty()) notice += ", ";
    notice += std::string(now.mode) + ": " + now.value + (now.isDefault ? " (default)" : "");
  }
  if (notice.empty()) return std::nullopt;
  return notice;
}

}  // namespace quatview
