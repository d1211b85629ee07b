#include "viewer/file_watch.h"

#include <utility>

namespace quatview {

FileWatch::FileWatch(std::string path) { watch(std::move(path)); }

void FileWatch::watch(std::string path) {
  path_ = std::move(path);
  seen_ = FileVersion::ofPath(path_);
  lastPoll_ = std::chrono::steady_clock::now();
}

bool FileWatch::changed() {
  const auto now = std::chrono::steady_clock::now();
  if (now - lastPoll_ < kWatchInterval) return false;
  lastPoll_ = now;
  const std::optional<FileVersion> stamp = FileVersion::ofPath(path_);
  if (stamp == seen_) return false;
  seen_ = stamp;
  return true;
}

}  // namespace quatview
