// quatview thumbnail MODEL OUT.png SIZE: a render for file managers that never hangs them.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <string>
#include <thread>

#include "commands/commands.h"
#include "core/error.h"
#include "core/files.h"

namespace quatview {

int runThumbnail(const ThumbnailOptions& options) {
  // A watchdog, not a cooperative check: the time may go anywhere (a huge file's parse, a slow draw).
  // Past the limit the process ends at once with exit 3. The PNG is written to a temporary file and
  // renamed when complete, so no partial thumbnail is ever left under the output's name; _exit skips
  // the temporary's own clean-up, so the watchdog removes it first (a timeout during the write).
  const auto limit = std::chrono::duration<double>(options.timeLimitSeconds);
  std::ostringstream text;
  text << options.render.model << ": the thumbnail took longer than " << options.timeLimitSeconds
       << " s (--time-limit)";
  const std::string line = messageLine("quatview: error: ", text.str()) + "\n";
  std::thread([line, limit] {
    std::this_thread::sleep_for(limit);
    if (write(STDERR_FILENO, line.data(), line.size()) < 0) {
    }
    removeOpenTemporaries();
    _exit(kExitSystem);
  }).detach();
  return runRender(options.render);
}

}  // namespace quatview
