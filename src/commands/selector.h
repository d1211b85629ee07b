#pragma once
// Choosing one of a file's animations or cameras on the command line: by index or by name.
#include <string>
#include <vector>

#include "core/error.h"

namespace quatview {

// The index `selector` names among `names` (a decimal index, else an exact name); InputError naming the
// model, the flag and the choices when none matches.
inline int resolveSelector(const std::string& path, const std::string& flag, const std::string& selector,
                           const std::vector<std::string>& names, const char* what) {
  const bool digits =
      !selector.empty() && selector.size() <= 9 && selector.find_first_not_of("0123456789") == std::string::npos;
  if (digits && std::stoul(selector) < names.size()) return static_cast<int>(std::stoul(selector));
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == selector) return static_cast<int>(i);
  std::string choices;
  for (std::size_t i = 0; i < names.size() && i < 20; ++i)
    choices += (i ? ", " : "") + std::to_string(i) + (names[i].empty() ? "" : " (" + names[i] + ")");
  if (names.size() > 20) choices += ", ...";
  throw InputError(
      path, flag,
      "the file has no " + std::string(what) + " \"" + selector + "\"" +
          (names.empty() ? " (it has none)" : "; it has " + std::to_string(names.size()) + ": " + choices));
}

template <typename T>
std::vector<std::string> namesOf(const std::vector<T>& items) {
  std::vector<std::string> names;
  names.reserve(items.size());
  for (const T& item : items) names.push_back(item.name);
  return names;
}

}  // namespace quatview
