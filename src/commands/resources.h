#pragma once
// quatview's own files, found relative to the executable so that an installed tree can be moved
// (PREFIX/bin/quatview reads PREFIX/share/quatview/...); a build tree, which has no share/ beside
// it, falls back to the source tree it was configured from.
#include <string>

namespace quatview {

// The folder of the running executable (/proc/self/exe), or "" when it cannot be read.
std::string executableDirectory();

// EXE_DIR/../share/quatview/NAME when it exists, else SOURCE_DIR/assets/NAME.
std::string resourcePath(const std::string& name);

// The bundled default model: resourcePath("quatview_axes.gltf").
std::string defaultModelPath();

}  // namespace quatview
