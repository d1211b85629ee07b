#pragma once
// What the HUD says about the look beyond its panels, apart from ImGui: the modes a key switches (the
// shading, the tone mapper, the image light...), each named on screen while it is not its default, and
// the short notice a change of one shows.
#include <optional>
#include <string>
#include <vector>

#include "core/orbit.h"
#include "render/view_settings.h"
#include "viewer/viewer_keys.h"

namespace quatview {

// One mode as it is now: "shading" "metallic", not the default, switched by M.
struct ModeState {
  const char* mode;   // "shading", "tone map", "image light"...
  std::string value;  // "metallic", "aces", "off"
  bool isDefault;     // the built-in default (what a new user sees)
  KeyCommand key;     // the key that switches it
};

// Every mode, in one order (the table in hud_status.cpp). The image light is a mode only when one is
// loaded (with --environment none there is nothing to switch).
std::vector<ModeState> modeStates(const ViewSettings& view, RotationMode rotation, bool environmentLoaded);
// The lines the HUD shows: "shading: metallic (M)" for each mode not at its default.
std::vector<std::string> switchedModes(const std::vector<ModeState>& states);
// The notice for a change from `before` to `after` (the same modes): "shading: metallic", or
// "shading: lit (default)" when it went back; several changes are joined by ", "; none when nothing changed.
std::optional<std::string> modeNotice(const std::vector<ModeState>& before, const std::vector<ModeState>& after);

// How long a notice stays on screen.
inline constexpr double kNoticeSeconds = 2.0;

}  // namespace quatview
