#pragma once
// A case's baseline as read from the baselines folder: absent, its bytes and what they decode to (a
// PNG's pixels, a WebP's frames), or why it cannot be used. Internal to the suite.
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/files.h"
#include "image/image.h"

namespace quatview {

template <typename Decoded>
struct BaselineFile {
  bool exists = false;
  std::string bytes;
  Decoded decoded{};
  std::string error;  // a file that cannot be read or decoded
};

// `decode(bytes, maxBytes)` turns the file's bytes into the Decoded value; what it throws for bad
// input (InputError, ImageError) becomes the baseline's error, naming the file.
template <typename Decode>
auto readBaselineFile(const std::string& path, std::uint64_t maxBytes, Decode decode)
    -> BaselineFile<decltype(decode(std::string(), maxBytes))> {
  BaselineFile<decltype(decode(std::string(), maxBytes))> baseline;
  struct stat status {};
  if (::lstat(path.c_str(), &status) != 0 && errno == ENOENT) return baseline;
  baseline.exists = true;
  try {
    baseline.bytes = readRegularFile(path, maxBytes, "--max-image-bytes");
    baseline.decoded = decode(baseline.bytes, maxBytes);
  } catch (const InputError& e) {
    baseline.error = "baseline " + path + ": " + e.reason();
  } catch (const ImageError& e) {
    baseline.error = "baseline " + path + ": " + e.what();
  }
  return baseline;
}

}  // namespace quatview
