// quatview validate: every error and warning the loader finds, with the Khronos glTF-Validator's code
// (or a QUATVIEW_ one), the JSON pointer and a message. Exit 1 with errors, 0 without, 2 unreadable.
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "core/error.h"

namespace quatview {
namespace {

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    default: return "info";
  }
}

}  // namespace

int runValidate(const ValidateOptions& options) {
  return forEachModel(options.models, [&](const std::string& model) {
    const ValidationReport report = validateGltf(model, options.load);  // InputError: unreadable, exit 2
    const std::size_t errors = report.count(Severity::Error), warnings = report.count(Severity::Warning);
    if (options.json) {
      nlohmann::ordered_json j;
      j["file"] = model;
      j["errors"] = errors;
      j["warnings"] = warnings;
      j["issues"] = nlohmann::ordered_json::array();
      for (const Issue& i : report.issues)
        j["issues"].push_back({{"severity", severityName(i.severity)},
                               {"code", i.code},
                               {"pointer", i.pointer},
                               {"message", i.message},
                               {"refusedByRender", i.refuses}});
      std::cout << j.dump() << "\n";  // JSON Lines: one model's report per line
    } else {
      for (const Issue& i : report.issues)
        std::cout << model << ": " << severityName(i.severity) << " " << i.code << ": "
                  << (i.pointer.empty() ? "" : dottedPointer(i.pointer) + ": ") << i.message
                  << (i.refuses ? " [render refuses]" : "") << "\n";
      std::cout << model << ": " << errors << (errors == 1 ? " error, " : " errors, ") << warnings
                << (warnings == 1 ? " warning" : " warnings") << "\n";
    }
    return errors > 0 || (options.load.strict && warnings > 0) ? kExitDiffer : kExitOk;
  });
}

}  // namespace quatview
