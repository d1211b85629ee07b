#include "window/hud_outline.h"

#include <algorithm>
#include <cstddef>
#include <string>

#include <imgui.h>

#include "scene/node_visibility.h"
#include "viewer/viewer_control.h"

namespace quatview {
namespace {

// A file of up to this many nodes opens with its whole tree open; a bigger one with its roots alone.
constexpr std::size_t kOpenTreeNodes = 64;
// Primitives listed under a material before "... N more".
constexpr std::size_t kListedUses = 64;

InputEvent nodeHidden(int node, bool hidden) {
  InputEvent e = controlEvent(ViewerControl::NodeHidden, node);
  e.values[1] = hidden ? 1 : 0;
  return e;
}

void drawMaterials(const Scene& scene, const SceneOutline& outline) {
  if (!ImGui::CollapsingHeader("materials")) return;
  for (const OutlineMaterial& material : outline.materials) {
    const std::string title = material.label + " (" + std::to_string(material.uses.size()) +
                              (material.uses.size() == 1 ? " primitive)" : " primitives)");
    ImGui::PushID(material.material);
    if (ImGui::TreeNode("##material", "%s", title.c_str())) {
      for (std::size_t i = 0; i < material.uses.size() && i < kListedUses; ++i) {
        const MaterialUse& use = material.uses[i];
        ImGui::BulletText("node %s: mesh %d primitive %d", nodeLabel(scene, use.node).c_str(), use.mesh, use.primitive);
      }
      if (material.uses.size() > kListedUses) ImGui::TextDisabled("... %zu more", material.uses.size() - kListedUses);
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

}  // namespace

void OutlinePanel::draw(const Scene& scene, const SceneOutline& outline, const ViewSettings& view, int framedNode,
                        int selectedNode, std::vector<InputEvent>& events) {
  const std::vector<bool> shown = shownNodes(scene, view.hiddenNodes, view.isolatedNode);
  // A new selection opens its parents and is scrolled to, once (then the user may close them again).
  const bool reveal = selectedNode != revealed_ && outline.shown(selectedNode);
  revealed_ = selectedNode;
  std::vector<bool> opening(outline.nodes.size(), false);
  if (reveal)
    for (int n : outline.ancestors(selectedNode)) opening[static_cast<std::size_t>(n)] = true;
  const bool openAll = outline.order.size() <= kOpenTreeNodes;

  ImGui::Text("%zu nodes%s%s", outline.order.size(), view.hiddenNodes.empty() ? "" : ", some hidden",
              view.isolatedNode >= 0 ? ", one isolated" : "");
  // The names take what the panel's width leaves beside the three columns of controls.
  const ImGuiTableFlags tableFlags = ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_RowBg;
  ImGui::PushStyleVar(ImGuiStyleVar_IndentSpacing, 0.75f * ImGui::GetFontSize());  // deep trees keep their names
  if (ImGui::BeginTable("nodes", 4, tableFlags)) {
    ImGui::TableSetupColumn("node", ImGuiTableColumnFlags_WidthStretch);
    ImGui::TableSetupColumn("shown", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("isolate", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("frame", ImGuiTableColumnFlags_WidthFixed);
    // Depth first, parents before children: a node is drawn when every node above it is open (the
    // tree's levels pushed so far), without recursion (a hostile file may nest deeply).
    int openDepth = 0;
    for (int n : outline.order) {
      const OutlineNode& node = outline.nodes[static_cast<std::size_t>(n)];
      if (node.depth > openDepth) continue;  // under a closed node
      for (; openDepth > node.depth; --openDepth) ImGui::TreePop();
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_SpanFullWidth | ImGuiTreeNodeFlags_OpenOnArrow;
      if (node.children.empty()) flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
      if (openAll || node.depth == 0) flags |= ImGuiTreeNodeFlags_DefaultOpen;
      if (n == selectedNode) flags |= ImGuiTreeNodeFlags_Selected;
      if (opening[static_cast<std::size_t>(n)]) ImGui::SetNextItemOpen(true);
      if (!shown[static_cast<std::size_t>(n)])
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      // Its own id, not under a PushID: an open node stays pushed for its children's rows.
      const std::string id = "node" + std::to_string(n);
      const bool open = ImGui::TreeNodeEx(id.c_str(), flags, "%s", node.label.c_str());
      if (!shown[static_cast<std::size_t>(n)]) ImGui::PopStyleColor();
      if (!node.carries.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", node.carries.c_str());
      if (reveal && n == selectedNode) ImGui::SetScrollHereY();
      if (open && !node.children.empty()) ++openDepth;

      ImGui::PushID(n);
      ImGui::TableSetColumnIndex(1);
      const bool hidden = std::binary_search(view.hiddenNodes.begin(), view.hiddenNodes.end(), n);
      bool visible = !hidden;
      if (ImGui::Checkbox("##shown", &visible)) events.push_back(nodeHidden(n, !visible));
      ImGui::TableSetColumnIndex(2);
      const bool isolated = view.isolatedNode == n;
      if (isolated) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyle().Colors[ImGuiCol_ButtonActive]);
      if (ImGui::SmallButton(isolated ? "all" : "isolate"))
        events.push_back(controlEvent(ViewerControl::IsolatedNode, isolated ? -1 : n));
      if (isolated) ImGui::PopStyleColor();
      ImGui::TableSetColumnIndex(3);
      if (node.meshBelow) {
        const bool framed = framedNode == n;
        if (framed) ImGui::PushStyleColor(ImGuiCol_Button, ImGui::GetStyle().Colors[ImGuiCol_ButtonActive]);
        if (ImGui::SmallButton(framed ? "whole" : "frame"))
          events.push_back(controlEvent(ViewerControl::FramedNode, framed ? -1 : n));
        if (framed) ImGui::PopStyleColor();
      }
      ImGui::PopID();
    }
    for (; openDepth > 0; --openDepth) ImGui::TreePop();
    ImGui::EndTable();
  }
  ImGui::PopStyleVar();
  drawMaterials(scene, outline);
}

}  // namespace quatview
