#include "gltf/issues.h"

#include <cctype>

namespace quatview {

std::string dottedPointer(const std::string& pointer) {
  std::string out;
  std::size_t at = 0;
  while (at < pointer.size()) {
    const std::size_t start = pointer[at] == '/' ? at + 1 : at;
    const std::size_t end = std::min(pointer.find('/', start), pointer.size());
    std::string token;
    for (std::size_t i = start; i < end; ++i) {
      if (pointer[i] == '~' && i + 1 < end) {
        token += pointer[i + 1] == '1' ? '/' : '~';
        ++i;
      } else {
        token += pointer[i];
      }
    }
    const bool number = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    if (number && !out.empty())
      out += "[" + token + "]";
    else
      out += (out.empty() ? "" : ".") + token;
    at = end;
  }
  return out;
}

std::string pointerFromDotted(const std::string& dotted) {
  std::string out;
  std::string token;
  const auto flush = [&] {
    if (token.empty()) return;
    std::string escaped;
    for (char c : token) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    out += "/" + escaped;
    token.clear();
  };
  for (char c : dotted) {
    if (c == '.' || c == '[' || c == ']')
      flush();
    else
      token += c;
  }
  flush();
  return out;
}

}  // namespace quatview
