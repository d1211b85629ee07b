// quatview's entry point: parse, run, and turn every failure into one line on stderr and an exit code.
#include <iostream>
#include <new>
#include <stdexcept>

#include "cli/options.h"
#include "commands/batch.h"
#include "commands/commands.h"
#include "commands/window_module.h"
#include "core/error.h"

int main(int argc, char** argv) {
  using namespace quatview;
  try {
    const Command command = parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    setVerbosity(command.verbosity);
    for (const std::string& w : command.warnings) printWarning("", w);
    switch (command.kind) {
      case CommandKind::Help: std::cout << helpText(command.helpTopic); return kExitOk;
      case CommandKind::Version: std::cout << "quatview " << QUATVIEW_VERSION << "\n"; return kExitOk;
      case CommandKind::View: return runViewModule(command.viewer);  // GLFW, ImGui, X11 for `view` only
      case CommandKind::Render:
        return command.render.batch.empty() ? runRender(command.render)
                                            : runBatch(command.render.batch, command.batchDefaults);
      case CommandKind::Compare: return runCompare(command.compare);
      case CommandKind::Info: return runInfo(command.info);
      case CommandKind::Verify: return runVerify(command.verify);
      case CommandKind::Validate: return runValidate(command.validate);
      case CommandKind::Animate: return runAnimate(command.animate);
      case CommandKind::Thumbnail: return runThumbnail(command.thumbnail);
    }
  } catch (const InputError& e) {
    // "-" named alone would read as a typo: say which stream it is.
    const std::string text =
        e.path() == "-" ? InputError(shownInput(e.path()), e.where(), e.reason()).what() : e.what();
    std::cerr << messageLine("quatview: error: ", text) << "\n";
    return kExitBadInput;
  } catch (const SystemError& e) {
    std::cerr << messageLine("quatview: error: ", e.what()) << "\n";
    return kExitSystem;
  } catch (const std::bad_alloc&) {
    std::cerr << "quatview: error: out of memory\n";
    return kExitSystem;
  } catch (const std::exception& e) {
    // Every bad flag or file is an InputError; anything else escaping is a bug of quatview's, reported as
    // a failure of the system (3), never as the user's (2).
    std::cerr << messageLine("quatview: error: internal error: ", e.what()) << "\n";
    return kExitSystem;
  }
  return kExitSystem;
}
