#include "window/hud_files.h"

#include <algorithm>
#include <system_error>
#include <utility>

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace quatview {
namespace fs = std::filesystem;

void FileBrowserPanel::open(const fs::path& folder, std::vector<std::string> recent) {
  recent_ = std::move(recent);
  visible_ = true;
  std::error_code error;
  const fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, error);
  enter(error ? folder : absolute.lexically_normal());
}

void FileBrowserPanel::enter(const fs::path& folder) {
  folder_ = folder;
  entries_ = listFolder(folder_);
  filter_.clear();
  refilter();
}

void FileBrowserPanel::refilter() {
  shown_ = filterEntries(entries_, filter_);
  // The first model (or entry) that matches, so that typing a name and Enter opens it.
  selected_ = 0;
  if (!filter_.empty()) {
    const auto model = std::find_if(shown_.begin(), shown_.end(), [](const BrowserEntry& e) { return !e.folder; });
    if (model != shown_.end()) selected_ = static_cast<std::size_t>(model - shown_.begin());
  }
  scrollToSelection_ = true;
}

std::optional<std::string> FileBrowserPanel::activate(std::size_t index) {
  if (index >= shown_.size()) return std::nullopt;
  const BrowserEntry entry = shown_[index];
  if (entry.folder) {
    enter(entry.name == ".." ? folder_.parent_path() : folder_ / entry.name);
    return std::nullopt;
  }
  visible_ = false;
  return (folder_ / entry.name).string();
}

std::optional<std::string> FileBrowserPanel::type(const std::vector<TypedKey>& typed) {
  for (const TypedKey& t : typed) {
    if (!visible_) break;
    if (t.codepoint >= 0x20 && t.codepoint < 0x7f) {  // a file name's filter: ASCII is enough to type one
      filter_ += static_cast<char>(t.codepoint);
      refilter();
      continue;
    }
    if (t.codepoint != 0) continue;
    switch (t.key) {
      case GLFW_KEY_BACKSPACE:
        if (!filter_.empty()) {
          filter_.pop_back();
          refilter();
        } else {
          enter(folder_.parent_path());
        }
        break;
      case GLFW_KEY_UP:
      case GLFW_KEY_DOWN:
        selected_ = moveSelection(selected_, t.key == GLFW_KEY_UP ? -1 : 1, shown_.size());
        scrollToSelection_ = true;
        break;
      case GLFW_KEY_ENTER:
      case GLFW_KEY_KP_ENTER:
        if (std::optional<std::string> chosen = activate(selected_)) return chosen;
        break;
      case GLFW_KEY_ESCAPE: visible_ = false; break;
      default: break;
    }
  }
  return std::nullopt;
}

std::optional<std::string> FileBrowserPanel::draw(float scale) {
  if (!visible_) return std::nullopt;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float margin = 10 * scale, font = ImGui::GetFontSize();
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 2), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::max(1.0f, std::min(40 * font, display.x - 2 * margin)),
                                  std::max(1.0f, std::min(30 * font, display.y - 2 * margin))),
                           ImGuiCond_Always);
  std::optional<std::string> chosen;
  ImGui::Begin("files", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextDisabled("%s", folder_.string().c_str());
  ImGui::Text("filter: %s_", filter_.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("  Enter opens, Esc closes");
  const float recentRows = recent_.empty() ? 0 : static_cast<float>(std::min<std::size_t>(recent_.size(), 10) + 2);
  const float listHeight =
      std::max(2 * font, ImGui::GetContentRegionAvail().y - recentRows * ImGui::GetTextLineHeightWithSpacing());
  ImGui::BeginChild("entries", ImVec2(0, listHeight), true);
  if (shown_.empty()) ImGui::TextDisabled("no folder or .gltf/.glb file matches");
  for (std::size_t i = 0; i < shown_.size(); ++i) {
    const BrowserEntry& e = shown_[i];
    const std::string label = e.folder ? e.name + "/" : e.name;
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::Selectable(label.c_str(), i == selected_, ImGuiSelectableFlags_AllowDoubleClick)) {
      selected_ = i;
      if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) chosen = activate(i);
    }
    if (i == selected_ && scrollToSelection_) ImGui::SetScrollHereY();
    ImGui::PopID();
    if (chosen || shown_.size() <= i || !visible_) break;  // activate() listed another folder, or closed
  }
  scrollToSelection_ = false;
  ImGui::EndChild();
  if (!recent_.empty() && !chosen) {
    ImGui::TextDisabled("recent files:");
    for (const std::string& r : recent_)
      if (ImGui::Selectable(r.c_str())) {
        visible_ = false;
        chosen = r;
        break;
      }
  }
  ImGui::End();
  return chosen;
}

std::string FileBrowserPanel::describe() const {
  std::string text = "files " + folder_.string() + " filter '" + filter_ + "' " + std::to_string(shown_.size()) +
                     " of " + std::to_string(entries_.size()) + " entries";
  if (selected_ < shown_.size()) text += ", selected " + shown_[selected_].name;
  return text;
}

}  // namespace quatview
