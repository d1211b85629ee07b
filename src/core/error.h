#pragma once
// The one error type for bad input (a file or an argument). The CLI prints it as
// `quatview: error: PATH: where: reason` and exits 2.
#include <stdexcept>
#include <string>

namespace quatview {

class InputError : public std::runtime_error {
 public:
  // path: the file (or "" for an argument); where: a place in it such as
  // "meshes[2].primitives[0].attributes.POSITION" (or ""); reason: what is wrong.
  InputError(std::string path, std::string where, std::string reason)
      : std::runtime_error(join(path, where, reason)),
        path_(std::move(path)),
        where_(std::move(where)),
        reason_(std::move(reason)) {}
  const std::string& path() const { return path_; }
  const std::string& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string join(const std::string& path, const std::string& where, const std::string& reason) {
    std::string text = path;
    for (const std::string* part : {&where, &reason}) {
      if (part->empty()) continue;
      if (!text.empty()) text += ": ";
      text += *part;
    }
    return text;
  }
  std::string path_, where_, reason_;
};

}  // namespace quatview

namespace quatview {

// The system failed (no GL context, cannot write a file): exit 3.
class SystemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quatview

namespace quatview {

// Longest line quatview prints for one error or warning, prefix included.
inline constexpr std::size_t kMaxMessageLine = 300;

// `prefix + text` as one line of at most kMaxMessageLine characters: control characters (a newline in
// a library's message, bytes of a hostile file name) become spaces, and an over-long middle is elided
// so both the file and the reason's end stay readable.
inline std::string messageLine(const std::string& prefix, const std::string& text) {
  std::string line = prefix;
  for (char c : text) line += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
  if (line.size() <= kMaxMessageLine) return line;
  const std::size_t keep = kMaxMessageLine - 3, head = keep * 2 / 3;
  return line.substr(0, head) + "..." + line.substr(line.size() - (keep - head));
}

}  // namespace quatview
