#pragma once
// `quatview view` lives in a module of its own, quatview-window.so (the window host, the HUD, the event
// loop, with GLFW, ImGui and through them X11 and GLX), loaded only for `view`: the other commands never
// load those libraries.
#include "cli/options.h"

namespace quatview {

// The module's entry point, looked up by this name.
inline constexpr const char* kWindowModuleEntry = "quatview_run_view";
using WindowModuleEntry = int (*)(const ViewOptions* options);

// Loads quatview-window.so from beside the executable (a build tree) or from ../lib/quatview/ (an
// install), both found from /proc/self/exe, and runs `view` in it. Throws SystemError when the module
// is missing or cannot be loaded (an InputError or SystemError of the view itself passes through).
int runViewModule(const ViewOptions& options);

}  // namespace quatview
