#include "viewer/file_watch.h"

#include <sys/stat.h>

#include <utility>

namespace quatview {

FileWatch::FileWatch(std::string path) { watch(std::move(path)); }

void FileWatch::watch(std::string path) {
  path_ = std::move(path);
  seen_ = stampNow();
  lastPoll_ = std::chrono::steady_clock::now();
}

FileWatch::Stamp FileWatch::stampNow() const {
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) return Stamp{};  // stat only: the file is never opened here
  return {true, st.st_dev, st.st_ino, st.st_size,
          static_cast<long long>(st.st_mtim.tv_sec) * 1000000000LL + st.st_mtim.tv_nsec};
}

bool FileWatch::changed() {
  const auto now = std::chrono::steady_clock::now();
  if (now - lastPoll_ < kWatchInterval) return false;
  lastPoll_ = now;
  const Stamp stamp = stampNow();
  if (stamp == seen_) return false;
  seen_ = stamp;
  return true;
}

}  // namespace quatview
