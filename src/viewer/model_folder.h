#pragma once
// Page Down / Page Up in the viewer: the .gltf and .glb files beside a model, in name order.
#include <optional>
#include <string>

namespace quatview {

// A .gltf or .glb name (the extension in any case).
bool isModelFileName(const std::string& name);

// The model `step` places after `path` (negative: before) among the .gltf/.glb files of its folder, in
// byte order of their names, wrapping around at the ends; `path` need not be one of them any more (a
// file deleted since). Only names are read here (the model itself is loaded, within its budgets, by the
// loader). Nullopt when the folder holds no other model or cannot be listed.
std::optional<std::string> neighbourModel(const std::string& path, int step);

}  // namespace quatview
