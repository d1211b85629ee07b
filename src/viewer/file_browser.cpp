#include "viewer/file_browser.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "viewer/model_folder.h"

namespace quatview {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool byName(const BrowserEntry& a, const BrowserEntry& b) {
  const std::string la = lower(a.name), lb = lower(b.name);
  return la != lb ? la < lb : a.name < b.name;
}

}  // namespace

std::vector<BrowserEntry> listFolder(const fs::path& folder) {
  std::vector<BrowserEntry> folders, models;
  std::error_code error;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (folders.size() + models.size() >= kMaxBrowserEntries) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code kind;
    if (it->is_directory(kind))  // a symlink to a folder too
      folders.push_back({name, true});
    else if (isModelFileName(name))
      models.push_back({name, false});  // not only regular files: the loader refuses the others by name
  }
  std::sort(folders.begin(), folders.end(), byName);
  std::sort(models.begin(), models.end(), byName);
  std::vector<BrowserEntry> entries;
  const fs::path absolute = fs::absolute(folder, error);
  if (error || absolute.lexically_normal() != absolute.root_path()) entries.push_back({"..", true});
  entries.insert(entries.end(), folders.begin(), folders.end());
  entries.insert(entries.end(), models.begin(), models.end());
  return entries;
}

std::vector<BrowserEntry> filterEntries(const std::vector<BrowserEntry>& entries, std::string_view filter) {
  if (filter.empty()) return entries;
  const std::string wanted = lower(filter);
  std::vector<BrowserEntry> kept;
  for (const BrowserEntry& e : entries)
    if (e.name != ".." && lower(e.name).find(wanted) != std::string::npos) kept.push_back(e);
  return kept;
}

std::size_t moveSelection(std::size_t selected, int step, std::size_t count) {
  if (count == 0) return 0;
  const long next = static_cast<long>(std::min(selected, count - 1)) + step;
  return static_cast<std::size_t>(std::clamp(next, 0L, static_cast<long>(count) - 1));
}

}  // namespace quatview
