#pragma once
// glTF 2.0 (.gltf, .glb, data URIs) -> validated Scene. The JSON is parsed once, checked, and converted
// into tinygltf's typed Model (gltf_document.h), whose types stay inside the loader's files
// (gltf_loader.cpp, gltf_document.*, gltf_builder.*, gltf_accessors.*). Every accessor is checked against its
// buffer view and buffer before it is read.
#include <string>
#include <vector>

#include "gltf/issues.h"
#include "gltf/load_options.h"
#include "scene/scene.h"

namespace quatview {

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // one line each, without the file name
};

// Loads `path`. Throws InputError (core/error.h) naming the file, the place in it and the reason.
// Refuses (InputError naming the place) what the Khronos glTF-Validator calls an error that changes what
// would be drawn, and with options.strict any warning too; other findings become warnings.
LoadedScene loadGltf(const std::string& path, const LoadOptions& options = {});

// Everything the pre-pass and the conversion find, the file's warnings included. Throws InputError only
// when the file cannot be read at all (missing, not a regular file, not glTF, a broken GLB container).
ValidationReport validateGltf(const std::string& path, const LoadOptions& options = {});

}  // namespace quatview
