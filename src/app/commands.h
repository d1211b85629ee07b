#pragma once
// The work behind each command; each returns the process exit code.
#include "app/options.h"

namespace quatview {

enum ExitCode : int { kExitOk = 0, kExitDiffer = 1, kExitBadInput = 2, kExitSystem = 3 };

int runRender(const RenderOptions& options);
int runCompare(const CompareCommandOptions& options);
int runInfo(const InfoOptions& options);

// The bundled default model (assets/quatview_axes.gltf).
std::string defaultModelPath();

// Prints "quatview: warning: PATH: text" on stderr.
void printWarning(const std::string& path, const std::string& text);

}  // namespace quatview
