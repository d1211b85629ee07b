#include "window/hud_selection.h"

#include <cstdio>

#include <imgui.h>

namespace quatview {
namespace {

const ImU32 kMeasureColor = IM_COL32(255, 140, 0, 255);  // the outline's orange (render/selection_outline.h)

}  // namespace

bool beginSelectionPanel(const HudSelection& s, float scale) {
  if (!s.shown()) return false;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 10 * scale;
  ImGui::SetNextWindowPos(ImVec2(margin, display.y - margin), ImGuiCond_Always, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.75f);
  ImGui::Begin("selection", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoFocusOnAppearing |
                   ImGuiWindowFlags_NoMove);
  if (s.picked) {
    const SurfacePick& p = *s.picked;
    ImGui::Text("node %d %s   mesh %d   primitive %d", p.node, s.nodeName.c_str(), p.mesh, p.primitive);
    if (p.material >= 0)
      ImGui::Text("material %d %s   triangle %d", p.material, s.materialName.c_str(), p.triangle);
    else
      ImGui::Text("default material   triangle %d", p.triangle);
    if (p.instance >= 0) ImGui::Text("instance %d", p.instance);
    ImGui::Text("point  %.4g, %.4g, %.4g", static_cast<double>(p.world.x), static_cast<double>(p.world.y),
                static_cast<double>(p.world.z));
    ImGui::Text("normal %.3f, %.3f, %.3f", static_cast<double>(p.normal.x), static_cast<double>(p.normal.y),
                static_cast<double>(p.normal.z));
  }
  if (s.measuring) {
    if (s.measurement) {
      const glm::vec3 d = s.measurement->delta();
      ImGui::Text("measure: %.4g  (x %.4g, y %.4g, z %.4g)", static_cast<double>(s.measurement->distance()),
                  static_cast<double>(d.x), static_cast<double>(d.y), static_cast<double>(d.z));
    } else {
      ImGui::Text("measure: click %s point", s.points.empty() ? "a first" : "the second");
    }
  }
  return true;
}

void drawMeasurement(const HudSelection& s, float scale) {
  if (s.points.empty()) return;
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  const auto at = [](const glm::vec2& p) { return ImVec2(p.x, p.y); };
  if (s.points.size() == 2) draw->AddLine(at(s.points[0]), at(s.points[1]), kMeasureColor, 2 * scale);
  for (const glm::vec2& p : s.points) draw->AddCircleFilled(at(p), 4 * scale, kMeasureColor);
  if (s.measurement && s.points.size() == 2) {
    char label[32];
    std::snprintf(label, sizeof label, "%.4g", static_cast<double>(s.measurement->distance()));
    const glm::vec2 middle = (s.points[0] + s.points[1]) * 0.5f;
    const ImVec2 size = ImGui::CalcTextSize(label);
    const ImVec2 corner(middle.x - size.x / 2, middle.y - size.y - 6 * scale);
    draw->AddRectFilled(ImVec2(corner.x - 3 * scale, corner.y - 2 * scale),
                        ImVec2(corner.x + size.x + 3 * scale, corner.y + size.y + 2 * scale), IM_COL32(0, 0, 0, 190),
                        3 * scale);
    draw->AddText(corner, IM_COL32(255, 255, 255, 255), label);
  }
}

}  // namespace quatview
