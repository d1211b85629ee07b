// The window's open and recent files, GL-free: the recent list (kept, capped, read from whatever the
// state file holds, written atomically) and the file browser's folder listing, filter and selection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "viewer/file_browser.h"
#include "viewer/recent_files.h"

using namespace quatview;
namespace fs = std::filesystem;

namespace {

fs::path freshFolder(const std::string& name) {
  fs::path folder = fs::path(QUATVIEW_TEST_OUTPUT_DIR) / "viewer_open_test" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return fs::absolute(folder);
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

std::vector<std::string> names(const std::vector<BrowserEntry>& entries) {
  std::vector<std::string> out;
  out.reserve(entries.size());
  for (const BrowserEntry& e : entries) out.push_back(e.folder ? e.name + "/" : e.name);
  return out;
}

}  // namespace

TEST(RecentFiles, NewestFirstNoDuplicatesAtMostTen) {
  std::vector<std::string> list;
  for (int i = 0; i < 12; ++i) list = withRecentFile(list, "/models/m" + std::to_string(i) + ".glb");
  ASSERT_EQ(list.size(), kRecentFiles);
  EXPECT_EQ(list.front(), "/models/m11.glb");
  EXPECT_EQ(list.back(), "/models/m2.glb");
  list = withRecentFile(list, "/models/m5.glb");  // opened again: moves to the front, once
  EXPECT_EQ(list.front(), "/models/m5.glb");
  EXPECT_EQ(std::count(list.begin(), list.end(), "/models/m5.glb"), 1);
  EXPECT_EQ(list.size(), kRecentFiles);
  // A relative path is kept absolute, normalised.
  EXPECT_EQ(withRecentFile({}, "a/../b.glb").front(), (fs::current_path() / "b.glb").string());
}

TEST(RecentFiles, WrittenWholeAndReadBack) {
  const fs::path file = freshFolder("write") / "state" / "quatview" / "recent";
  const std::vector<std::string> list = {"/a/one.glb", "/b/two.gltf"};
  writeRecentFiles(file, list);  // makes the folders
  EXPECT_EQ(readRecentFiles(file), list);
  // No temporary is left beside it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(file.parent_path())) ++entries;
  EXPECT_EQ(entries, 1);
  // A folder where the file should be is refused, and left as it is.
  const fs::path blocked = freshFolder("blocked") / "recent";
  fs::create_directories(blocked);
  EXPECT_ANY_THROW(writeRecentFiles(blocked, list));
  EXPECT_TRUE(fs::is_directory(blocked));
}

TEST(RecentFiles, AHostileFileIsHarmless) {
  const fs::path folder = freshFolder("hostile");
  EXPECT_TRUE(readRecentFiles(folder / "missing").empty());
  EXPECT_TRUE(readRecentFiles(folder).empty());  // a folder
  EXPECT_TRUE(readRecentFiles({}).empty());
  // Garbage lines, a relative path, control characters, an overlong line and duplicates are dropped.
  write(folder / "garbled", std::string("/ok/one.glb\nrelative.glb\n/bad\x01name.glb\n\n") + std::string(5000, '/') +
                                "\n/ok/one.glb\n/ok/two.gltf\r\n/ok/three.glb");
  EXPECT_EQ(readRecentFiles(folder / "garbled"), (std::vector<std::string>{"/ok/one.glb", "/ok/three.glb"}));
  // More than ten lines: the first ten.
  std::string many;
  for (int i = 0; i < 30; ++i) many += "/m" + std::to_string(i) + ".glb\n";
  write(folder / "many", many);
  EXPECT_EQ(readRecentFiles(folder / "many").size(), kRecentFiles);
  // Larger than the budget: not read at all.
  write(folder / "huge", std::string(kMaxRecentFileBytes + 1, 'x'));
  EXPECT_TRUE(readRecentFiles(folder / "huge").empty());
}

TEST(RecentFiles, FollowsXdgStateHome) {
  const char* state = std::getenv("XDG_STATE_HOME");
  const std::string saved = state ? state : "";
  setenv("XDG_STATE_HOME", "/tmp/state", 1);
  EXPECT_EQ(recentFilesPath(), fs::path("/tmp/state/quatview/recent"));
  setenv("XDG_STATE_HOME", "relative", 1);  // not absolute: ignored, as the XDG spec says
  setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(recentFilesPath(), fs::path("/home/someone/.local/state/quatview/recent"));
  if (state)
    setenv("XDG_STATE_HOME", saved.c_str(), 1);
  else
    unsetenv("XDG_STATE_HOME");
}

TEST(FileBrowser, FoldersThenModelsInNameOrderHiddenLeftOut) {
  const fs::path folder = freshFolder("list");
  for (const char* name : {"b.glb", "A.gltf", "c.GLB", "notes.txt", ".hidden.glb"}) write(folder / name, "x");
  for (const char* name : {"zeta", "Alpha", ".git"}) fs::create_directory(folder / name);
  EXPECT_EQ(names(listFolder(folder)),
            (std::vector<std::string>{"../", "Alpha/", "zeta/", "A.gltf", "b.glb", "c.GLB"}));
  const std::vector<std::string> root = names(listFolder("/"));  // the root has no parent
  EXPECT_TRUE(root.empty() || root.front() != "../");
  EXPECT_EQ(names(listFolder(folder / "missing")), (std::vector<std::string>{"../"}));
}

TEST(FileBrowser, FilterIgnoresCaseAndSelectionStopsAtTheEnds) {
  const std::vector<BrowserEntry> entries = {
      {"..", true}, {"Engines", true}, {"engine.glb", false}, {"box.gltf", false}, {"ENGINE2.glb", false}};
  EXPECT_EQ(filterEntries(entries, "").size(), entries.size());
  EXPECT_EQ(names(filterEntries(entries, "engine")),
            (std::vector<std::string>{"Engines/", "engine.glb", "ENGINE2.glb"}));
  EXPECT_EQ(names(filterEntries(entries, ".GLTF")), (std::vector<std::string>{"box.gltf"}));
  EXPECT_TRUE(filterEntries(entries, "nothing").empty());
  EXPECT_EQ(moveSelection(0, -1, 3), 0u);
  EXPECT_EQ(moveSelection(0, 1, 3), 1u);
  EXPECT_EQ(moveSelection(2, 1, 3), 2u);
  EXPECT_EQ(moveSelection(7, -1, 3), 1u);  // a selection past a shortened list comes back into it
  EXPECT_EQ(moveSelection(0, 1, 0), 0u);
}
