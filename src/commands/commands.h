#pragma once
// The work behind each command (one file each); each returns the process exit code.
#include <functional>
#include <string>
#include <vector>

#include "cli/messages.h"
#include "cli/options.h"
#include "commands/resources.h"
#include "gltf/gltf_loader.h"

namespace quatview {

enum ExitCode : int { kExitOk = 0, kExitDiffer = 1, kExitBadInput = 2, kExitSystem = 3 };

int runView(const ViewOptions& options);               // in quatview-window.so (commands/window_module.h runs it)
int runRender(const RenderOptions& options);           // render_command.cpp
int runCompare(const CompareCommandOptions& options);  // compare_command.cpp
int runInfo(const InfoOptions& options);               // info_command.cpp
int runVerify(const VerifyOptions& options);           // verify_command.cpp
int runValidate(const ValidateOptions& options);       // validate_command.cpp
int runAnimate(const AnimateOptions& options);         // animate_command.cpp
int runThumbnail(const ThumbnailOptions& options);     // thumbnail_command.cpp

// Runs `run` on each model (info, validate) and returns the worst exit code. With one model its
// InputError goes to main(); with several, each failure is printed as main() prints it and the next
// model follows.
int forEachModel(const std::vector<std::string>& models, const std::function<int(const std::string&)>& run);

// Loads a model and prints its warnings (with --verbose, what it holds and the time); throws InputError.
LoadedScene loadModelWithWarnings(const std::string& path, const LoadOptions& options = {});

}  // namespace quatview
