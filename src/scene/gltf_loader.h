#pragma once
// glTF 2.0 (.gltf, .glb, data URIs) -> validated Scene. The only file that includes tiny_gltf.h is
// gltf_loader.cpp. Every accessor is checked against its buffer view and buffer before it is read.
#include <string>
#include <vector>

#include "scene/load_options.h"
#include "scene/scene.h"

namespace quatview {

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // one line each, without the file name
};

// Loads `path`. Throws InputError (core/error.h) naming the file, the place in it and the reason.
LoadedScene loadGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace quatview
