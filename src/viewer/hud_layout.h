#pragma once
// Where the HUD puts things, apart from ImGui: the disc the model is framed in, the strips beside it that
// panels may fill, the gizmo's corner, and the layout a frame ended with (printed by --hud-layout).
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

namespace quatview {

// Screen pixels in the window, y down.
struct HudRect {
  float x = 0, y = 0, width = 0, height = 0;
};

// The circle the framing fits the model's bounding sphere into, at any orientation: centred, of radius
// half the smaller side (the framing's margin keeps the model inside it).
bool coversFramedDisc(const HudRect& rect, float displayWidth, float displayHeight);
bool insideDisplay(const HudRect& rect, float displayWidth, float displayHeight);

// The width a panel gets in the strip left or right of the disc (less a margin each side), or 0 when the
// strip is narrower than `minWidth`: then the panel opens collapsed.
float stripPanelWidth(float displayWidth, float displayHeight, float margin, float minWidth);

// The help overlay takes the right of the window: as wide as 46 font sizes of text (its longest lines
// wrap) but at most half the window, less the margin. The scene is then shown scaled into the rest,
// whole and undistorted (so the help never hides the model it explains).
float helpPanelWidth(float displayWidth, float fontSize, float margin);
// Where the scene's picture goes while the help is shown: at the left, scaled by (the width left of the
// help) / (the window's width), centred vertically.
HudRect pictureBesideHelp(float displayWidth, float displayHeight, float helpWidth, float margin);

// The axes gizmo: a dark disc of radius `extent` in the bottom-right corner (the axes' labels inside it),
// the axes `length` pixels long from its centre.
struct GizmoPlace {
  float centreX = 0, centreY = 0, length = 0, extent = 0;
};
GizmoPlace gizmoPlace(float displayWidth, float displayHeight, float scale);

// A gizmo axis as drawn: the model's axis turned by the orientation, in view space (x right, y up, z
// towards the viewer), mapped to the screen (y down). Drawn back to front by `depth`.
struct GizmoAxis {
  int axis = 0;              // 0 x, 1 y, 2 z
  float endX = 0, endY = 0;  // the tip in window pixels
  float depth = 0;           // view-space z of the turned axis
};

// The three axes for `orientation`, back to front.
std::vector<GizmoAxis> gizmoAxes(const glm::quat& orientation, const GizmoPlace& place);

struct PanelLayout {
  std::string name;
  HudRect rect;
  bool collapsed = false;
};

struct HudLayout {
  float displayWidth = 0, displayHeight = 0;
  std::vector<PanelLayout> panels;
  bool gizmoShown = false;
  GizmoPlace gizmo;
  // "display 800x600; quatview 10 10 98 19 collapsed; gizmo 746.5 546.5 30 43.5": --hud-layout's line.
  std::string describe() const;
  // What the HUD said, for --hud-layout's hud-text line: "frame 36.2 ms (28 fps) | modes: shading:
  // metallic (M) | notice: shading: metallic | warnings: 1".
  std::string said;
};

}  // namespace quatview
