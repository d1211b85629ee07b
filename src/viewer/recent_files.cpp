#include "viewer/recent_files.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <system_error>

#include "core/error.h"
#include "core/files.h"

namespace quatview {
namespace fs = std::filesystem;

fs::path recentFilesPath() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && fs::path(state).is_absolute()) return fs::path(state) / "quatview" / "recent";
  const char* home = std::getenv("HOME");
  if (home && fs::path(home).is_absolute()) return fs::path(home) / ".local" / "state" / "quatview" / "recent";
  return {};
}

namespace {

bool usablePath(const std::string& line) {
  if (line.empty() || line.size() > kMaxRecentPathBytes || line[0] != '/') return false;
  return std::none_of(line.begin(), line.end(),
                      [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; });
}

}  // namespace

std::vector<std::string> readRecentFiles(const fs::path& file) {
  std::vector<std::string> list;
  if (file.empty()) return list;
  std::string text;
  try {
    text = readRegularFile(file.string(), kMaxRecentFileBytes);  // a FIFO or device is refused unopened
  } catch (const std::exception&) {
    return list;  // missing, unreadable, too large: no recent files
  }
  std::size_t start = 0;
  while (start < text.size() && list.size() < kRecentFiles) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string line = text.substr(start, end - start);
    start = end + 1;
    if (usablePath(line) && std::find(list.begin(), list.end(), line) == list.end()) list.push_back(std::move(line));
  }
  return list;
}

std::vector<std::string> withRecentFile(std::vector<std::string> list, const std::string& opened) {
  std::error_code error;
  fs::path absolute = fs::absolute(opened, error);
  const std::string path = error ? opened : absolute.lexically_normal().string();
  list.erase(std::remove(list.begin(), list.end(), path), list.end());
  list.insert(list.begin(), path);
  if (list.size() > kRecentFiles) list.resize(kRecentFiles);
  return list;
}

void writeRecentFiles(const fs::path& file, const std::vector<std::string>& list) {
  std::error_code error;
  fs::create_directories(file.parent_path(), error);
  if (error) throw InputError(file.string(), "", "cannot make its folder: " + error.message());
  AtomicFile out(file.string());
  for (const std::string& path : list)
    if (usablePath(path)) std::fprintf(out.stream(), "%s\n", path.c_str());
  out.commit();
}

}  // namespace quatview
