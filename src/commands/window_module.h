#pragma once
// `quatview view` lives in a module of its own, quatview-window.so (the window host, the HUD, the event
// loop, with GLFW, ImGui and through them X11 and GLX), loaded only for `view`: the other commands never
// load those libraries.
#include "cli/options.h"

namespace quatview {

// The module's entry point, looked up by this name.
inline constexpr const char* kWindowModuleEntry = "quatview_run_view";
using WindowModuleEntry = int (*)(const ViewOptions* options);

// The interface between the executable and the module: the entry's signature, ViewOptions and what the
// module takes from the executable (every layer's symbols). The module exports the version it was
// built with as `const int quatview_window_interface`; a module of another version (a stale install) is
// refused before its entry is called. Raise it with any change a module built before would misread.
inline constexpr int kWindowModuleInterface = 2;
inline constexpr const char* kWindowModuleInterfaceSymbol = "quatview_window_interface";

// Loads quatview-window.so from beside the executable (a build tree) or from ../lib/quatview/ (an
// install), both found from /proc/self/exe, and runs `view` in it. Throws SystemError when the module
// is missing, cannot be loaded or is of another interface version (naming its path and both versions);
// an InputError or SystemError of the view itself passes through.
int runViewModule(const ViewOptions& options);

}  // namespace quatview
