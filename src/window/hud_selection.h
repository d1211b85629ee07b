#pragma once
// The HUD's part of picking and measuring: a small panel in the bottom-left corner naming what is
// selected (node, mesh, primitive, material, instance, triangle, the point and normal) and the measure
// mode with its last distance, and the measurement drawn over the view as a line between its points
// with the distance as its label. Nothing is drawn while nothing is selected or measured.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/surface_pick.h"
#include "viewer/selection.h"

namespace quatview {

struct HudSelection {
  std::optional<SurfacePick> picked;
  std::string nodeName, materialName;  // of the picked node and material ("" unnamed)
  bool measuring = false;              // the measure mode is on (Shift+M)
  std::vector<glm::vec2> points;       // the measurement's points as seen, window coordinates
  std::optional<Measurement> measurement;
  bool shown() const { return picked || measuring; }
};

// The panel "selection" (ImGui::Begin; the caller ends it, recording its place) when shown(): true
// when it began. `scale` is the HUD's content scale.
bool beginSelectionPanel(const HudSelection& selection, float scale);
// The measurement's line, points and label over everything (ImGui's foreground list).
void drawMeasurement(const HudSelection& selection, float scale);

}  // namespace quatview
