#pragma once
// Which image light a picture is made with: a value the command line parses and the loaders take.
#include <string>
#include <utility>

namespace quatview {

// Where a picture's image light comes from (`--environment FILE.hdr|none`; the default, the studio).
struct EnvironmentSource {
  enum class Kind { Studio, None, HdrFile };
  Kind kind = Kind::Studio;
  std::string path;  // Kind::HdrFile: an equirectangular Radiance .hdr

  static EnvironmentSource none() { return {Kind::None, {}}; }
  static EnvironmentSource hdrFile(std::string path) { return {Kind::HdrFile, std::move(path)}; }
  bool operator==(const EnvironmentSource& other) const { return kind == other.kind && path == other.path; }
};

}  // namespace quatview
