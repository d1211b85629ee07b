#pragma once
// `view --watch`: whether the model's file changed on disk since it was last looked at.
#include <chrono>
#include <optional>
#include <string>

#include "core/files.h"

namespace quatview {

// Polls a file's identity and stamp (device, inode, size, modification time to the nanosecond) at most
// every kWatchInterval; a file replaced by rename (as editors and exporters save) is a change too.
class FileWatch {
 public:
  static constexpr std::chrono::milliseconds kWatchInterval{250};

  explicit FileWatch(std::string path);
  // True when the stamp differs from the one last seen (a missing file counts as a stamp of its own);
  // the new stamp becomes the one seen, so a failed load is tried again only after the next change.
  bool changed();
  void watch(std::string path);  // another file (Page Down, a drop): its present stamp is the one seen
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::optional<FileVersion> seen_;  // nullopt: no file
  std::chrono::steady_clock::time_point lastPoll_;
};

}  // namespace quatview
