#include "commands/window_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "commands/resources.h"
#include "core/error.h"

namespace quatview {

int runViewModule(const ViewOptions& options) {
  constexpr const char* kName = "quatview-window.so";
  const std::string directory = executableDirectory();
  if (directory.empty()) throw SystemError("cannot find the quatview executable (/proc/self/exe)");
  const std::filesystem::path folder = directory;
  std::error_code error;
  const std::vector<std::filesystem::path> candidates = {folder / kName,
                                                         folder.parent_path() / "lib" / "quatview" / kName};
  for (const std::filesystem::path& path : candidates) {
    if (!std::filesystem::exists(path, error)) continue;
    // Lazily first, so that a module of another version is named as such rather than by the first
    // symbol it misses; then every symbol, so a module that does not fit fails here, not mid-session.
    void* module = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
    if (!module) throw SystemError("cannot load the window module " + path.string() + ": " + dlerror());
    const auto* version = static_cast<const int*>(dlsym(module, kWindowModuleInterfaceSymbol));
    const std::string needed = "this quatview needs interface version " + std::to_string(kWindowModuleInterface);
    if (!version)
      throw SystemError("the window module " + path.string() + " has no interface version (" +
                        kWindowModuleInterfaceSymbol + "); " + needed + ": install the module built with it");
    if (*version != kWindowModuleInterface)
      throw SystemError("the window module " + path.string() + " is interface version " + std::to_string(*version) +
                        "; " + needed + ": install the module built with it");
    if (!dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD))
      throw SystemError("cannot load the window module " + path.string() + ": " + dlerror());
    const auto entry = reinterpret_cast<WindowModuleEntry>(dlsym(module, kWindowModuleEntry));
    if (!entry) throw SystemError("the window module " + path.string() + " has no " + kWindowModuleEntry);
    return entry(&options);  // never unloaded: GLFW and Mesa keep state until exit
  }
  throw SystemError("the window module is missing: no " + candidates[0].string() + " or " + candidates[1].string() +
                    " (`quatview render` works without it)");
}

}  // namespace quatview
