#pragma once
// The HUD's file browser (Ctrl+O): the folder's sub-folders and .gltf/.glb files, filtered as the user
// types, and the recent files (viewer/file_browser.h and recent_files.h hold the lists' logic). Keys
// come as the window's typed keys (ImGui 1.86 loses a press and release within one frame): characters
// filter, Backspace deletes, Up/Down select, Enter opens (a folder: goes into it), Esc closes. A click
// selects, a double click opens, a click on a recent file opens it. The file chosen is handed back as a
// path, which the HUD turns into a drop (so it opens, fails and records as a dropped file does).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "viewer/file_browser.h"
#include "window/window_host.h"

namespace quatview {

class FileBrowserPanel {
 public:
  // Shows the browser on `folder`, with the recent files listed below it.
  void open(const std::filesystem::path& folder, std::vector<std::string> recent);
  bool visible() const { return visible_; }
  // Feeds the typed keys (while visible); the file chosen, if one was.
  std::optional<std::string> type(const std::vector<TypedKey>& typed);
  // Builds the panel (between ImGui's NewFrame and Render) in a window of `scale`; the file chosen by
  // the mouse, if one was. "files" in the HUD's layout.
  std::optional<std::string> draw(float scale);
  std::string describe() const;  // "files /path/to/folder filter 'en' 3 of 7 entries, selected engine.glb"

 private:
  std::optional<std::string> activate(std::size_t index);  // Enter or a double click on shown_[index]
  void enter(const std::filesystem::path& folder);         // lists it, the filter cleared
  void refilter();
  std::filesystem::path folder_;
  std::vector<BrowserEntry> entries_, shown_;
  std::vector<std::string> recent_;
  std::string filter_;
  std::size_t selected_ = 0;
  bool visible_ = false;
  bool scrollToSelection_ = false;
};

}  // namespace quatview
