#include "viewer/hud_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace quatview {

bool coversFramedDisc(const HudRect& rect, float displayWidth, float displayHeight) {
  const float cx = displayWidth / 2, cy = displayHeight / 2, r = std::min(displayWidth, displayHeight) / 2;
  // The rectangle's point nearest the centre.
  const float nx = std::clamp(cx, rect.x, rect.x + rect.width), ny = std::clamp(cy, rect.y, rect.y + rect.height);
  return std::hypot(nx - cx, ny - cy) < r;
}

bool insideDisplay(const HudRect& rect, float displayWidth, float displayHeight) {
  return rect.x >= 0 && rect.y >= 0 && rect.x + rect.width <= displayWidth && rect.y + rect.height <= displayHeight;
}

float stripPanelWidth(float displayWidth, float displayHeight, float margin, float minWidth) {
  const float strip = (displayWidth - std::min(displayWidth, displayHeight)) / 2 - 2 * margin;
  return strip >= minWidth ? std::floor(strip) : 0.0f;
}

float helpPanelWidth(float displayWidth, float fontSize, float margin) {
  return std::floor(std::max(1.0f, std::min(46 * fontSize, displayWidth / 2 - margin)));
}

HudRect pictureBesideHelp(float displayWidth, float displayHeight, float helpWidth, float margin) {
  const float scale = std::clamp((displayWidth - helpWidth - 2 * margin) / displayWidth, 0.0f, 1.0f);
  const float width = std::floor(displayWidth * scale), height = std::floor(displayHeight * scale);
  return {0, std::floor((displayHeight - height) / 2), width, height};
}

GizmoPlace gizmoPlace(float displayWidth, float displayHeight, float scale) {
  const float length = 30 * scale, extent = 1.45f * length, margin = 10 * scale;
  return {displayWidth - margin - extent, displayHeight - margin - extent, length, extent};
}

std::vector<GizmoAxis> gizmoAxes(const glm::quat& orientation, const GizmoPlace& place) {
  std::vector<GizmoAxis> axes;
  for (int i = 0; i < 3; ++i) {
    glm::vec3 unit(0.0f);
    unit[i] = 1.0f;
    const glm::vec3 turned = orientation * unit;
    axes.push_back({i, place.centreX + place.length * turned.x, place.centreY - place.length * turned.y, turned.z});
  }
  std::sort(axes.begin(), axes.end(), [](const GizmoAxis& a, const GizmoAxis& b) { return a.depth < b.depth; });
  return axes;
}

std::string HudLayout::describe() const {
  char part[160];
  std::snprintf(part, sizeof part, "display %.0fx%.0f", static_cast<double>(displayWidth),
                static_cast<double>(displayHeight));
  std::string text = part;
  for (const PanelLayout& p : panels) {
    std::snprintf(part, sizeof part, "; %s %.0f %.0f %.0f %.0f %s", p.name.c_str(), static_cast<double>(p.rect.x),
                  static_cast<double>(p.rect.y), static_cast<double>(p.rect.width), static_cast<double>(p.rect.height),
                  p.collapsed ? "collapsed" : "open");
    text += part;
  }
  if (gizmoShown) {
    std::snprintf(part, sizeof part, "; gizmo %.1f %.1f %.1f %.1f", static_cast<double>(gizmo.centreX),
                  static_cast<double>(gizmo.centreY), static_cast<double>(gizmo.length),
                  static_cast<double>(gizmo.extent));
    text += part;
  }
  return text;
}

}  // namespace quatview
