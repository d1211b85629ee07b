#pragma once
// What the window's file browser (Ctrl+O, window/hud_files.h) lists, apart from ImGui: a folder's
// sub-folders and .gltf/.glb files, sorted, filtered by what the user typed, and the selection moved by
// keys. Only names are read here (a model is loaded, within its budgets, by the loader).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace quatview {

struct BrowserEntry {
  std::string name;  // "engine.glb", "models" (a folder), ".." (the parent)
  bool folder = false;
};

// A folder lists at most this many entries (a huge folder is cut, never read whole into the HUD).
inline constexpr std::size_t kMaxBrowserEntries = 10000;

// The entries of `folder`: ".." first (unless it is the root), then its folders, then its .gltf/.glb files,
// each group in name order ignoring case (then byte order). Hidden names (a leading '.') are left out.
// A folder that cannot be listed gives ".." alone.
std::vector<BrowserEntry> listFolder(const std::filesystem::path& folder);

// The entries whose name contains `filter`, ignoring ASCII case (all of them for an empty filter); ".."
// stays while the filter is empty.
std::vector<BrowserEntry> filterEntries(const std::vector<BrowserEntry>& entries, std::string_view filter);

// The selection after a key: Up (-1) and Down (+1) move within `count` entries, stopping at the ends;
// with no entries there is none (returns 0).
std::size_t moveSelection(std::size_t selected, int step, std::size_t count);

}  // namespace quatview
