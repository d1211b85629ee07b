#include "viewer/model_folder.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>
#include <vector>

namespace quatview {
namespace {

bool isModelName(const std::filesystem::path& name) {
  std::string extension = name.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".gltf" || extension == ".glb";
}

}  // namespace

bool isModelFileName(const std::string& name) { return isModelName(name); }

std::optional<std::string> neighbourModel(const std::string& path, int step) {
  namespace fs = std::filesystem;
  const fs::path current(path);
  const fs::path folder = current.has_parent_path() ? current.parent_path() : fs::path(".");
  std::error_code error;
  std::vector<std::string> names;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    const fs::path name = it->path().filename();
    // Entries that are not regular files (folders, FIFOs) are left to the loader, which refuses them by
    // name; here only a directory, which no one means as a model, is skipped.
    if (isModelName(name) && !it->is_directory(error)) names.push_back(name.string());
  }
  if (error) return std::nullopt;
  std::sort(names.begin(), names.end());
  const std::string own = current.filename().string();
  const auto at = std::lower_bound(names.begin(), names.end(), own);
  const bool listed = at != names.end() && *at == own;
  const auto count = static_cast<long>(names.size());
  if (count == 0 || (listed && count == 1)) return std::nullopt;
  // Unlisted: `at` is where it would be, so the next is `at` itself and the previous the one before.
  long index = at - names.begin();
  if (!listed && step > 0) index -= 1;
  const long next = ((index + step) % count + count) % count;
  return (folder / names[static_cast<std::size_t>(next)]).string();
}

}  // namespace quatview
