// A window module that does not fit the executable, for window.module_split: built with
// QUATVIEW_STALE_INTERFACE it exports the interface version after this tree's; without it, none at all
// (a module from before versions). The loader must refuse both, naming the path and the versions,
// before it calls the entry (which would return 0).
#include "commands/window_module.h"

#ifdef QUATVIEW_STALE_INTERFACE
extern "C" __attribute__((visibility("default"))) const int quatview_window_interface =
    quatview::kWindowModuleInterface + 1;
#endif

extern "C" __attribute__((visibility("default"))) int quatview_run_view(const quatview::ViewOptions* /*options*/) {
  return 0;
}
