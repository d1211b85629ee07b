#pragma once
// What validation finds in a glTF file: the Khronos glTF-Validator's codes and severities where it has
// one, a JSON pointer (RFC 6901) to the place, and whether the problem changes what would be drawn.
#include <string>
#include <vector>

namespace quatview {

enum class Severity { Error, Warning, Info };

struct Issue {
  Severity severity = Severity::Error;
  std::string code;      // e.g. "ACCESSOR_TOTAL_OFFSET_ALIGNMENT" (the validator's), or a QUATVIEW_ one
  std::string pointer;   // "/meshes/0/primitives/0/attributes/POSITION"; "" for the whole file
  std::string message;   // one line, numbers as the file wrote them
  bool refuses = false;  // the file cannot be drawn as written: render and view refuse it (exit 2)
};

struct ValidationReport {
  std::vector<Issue> issues;
  std::size_t count(Severity s) const {
    std::size_t n = 0;
    for (const Issue& i : issues) n += i.severity == s;
    return n;
  }
};

// "/meshes/0/primitives/0" -> "meshes[0].primitives[0]", the form error messages use.
std::string dottedPointer(const std::string& pointer);
// The reverse: "meshes[0].primitives[0]" -> "/meshes/0/primitives/0" (a place named by the converter).
std::string pointerFromDotted(const std::string& dotted);

}  // namespace quatview
