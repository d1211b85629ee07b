#pragma once
// One table per enum of the command line and the viewer: each value's name (as the user types it) and
// a line of help, so the parser, the viewer, the shader constants and the docs read one list.
#include <cstddef>
#include <optional>
#include <string>

namespace quatview {

template <typename Enum>
struct EnumInfo {
  const char* name;
  Enum value;
  const char* help;
};

// The name of `value` in `table`, or nullptr when the table has no row for it.
template <typename Enum, std::size_t N>
constexpr const char* enumName(const EnumInfo<Enum> (&table)[N], Enum value) {
  for (const EnumInfo<Enum>& row : table)
    if (row.value == value) return row.name;
  return nullptr;
}

// The value named `name`, or nullopt.
template <typename Enum, std::size_t N>
std::optional<Enum> enumValue(const EnumInfo<Enum> (&table)[N], const std::string& name) {
  for (const EnumInfo<Enum>& row : table)
    if (name == row.name) return row.value;
  return std::nullopt;
}

// The names in table order, joined by `separator` ("lit, unlit, normals").
template <typename Enum, std::size_t N>
std::string enumNames(const EnumInfo<Enum> (&table)[N], const char* separator = ", ") {
  std::string out;
  for (const EnumInfo<Enum>& row : table) out += (out.empty() ? "" : separator) + std::string(row.name);
  return out;
}

}  // namespace quatview
