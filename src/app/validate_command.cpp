// quatview validate: every error and warning the loader finds, with a code and the place in the file.
#include <iostream>

#include "app/commands.h"
#include "core/error.h"

namespace quatview {

int runValidate(const ValidateOptions& options) {
  try {
    const LoadedScene loaded = loadGltf(options.model, options.load);
    for (const std::string& w : loaded.warnings) std::cout << "warning: " << w << "\n";
    std::cout << "errors: 0, warnings: " << loaded.warnings.size() << "\n";
    return kExitOk;
  } catch (const InputError& e) {
    std::cout << "error: " << e.where() << ": " << e.reason() << "\n";
    std::cout << "errors: 1\n";
    return kExitDiffer;
  }
}

}  // namespace quatview
