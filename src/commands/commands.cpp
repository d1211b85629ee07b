// What the commands share: loading a model with its warnings.
#include "commands/commands.h"

#include <algorithm>
#include <iostream>

#include "core/error.h"
#include "core/files.h"
#include "gltf/gltf_loader.h"

namespace quatview {

LoadedScene loadModelWithWarnings(const std::string& path, const LoadOptions& options) {
  const StepTimer timer;
  LoadedScene loaded = loadGltf(path, options);
  for (const std::string& w : loaded.warnings) printWarning(path, w);
  const Scene& s = loaded.scene;
  timer.done("loaded " + shownInput(path) + ": " + std::to_string(s.nodes.size()) + " nodes, " +
             std::to_string(s.meshes.size()) + " meshes, " + std::to_string(s.drawnVertexCount()) + " vertices, " +
             std::to_string(s.drawnTriangleCount()) + " triangles, " + std::to_string(s.materials.size()) +
             " materials, " + std::to_string(s.textures.size()) + " textures, " + std::to_string(s.animations.size()) +
             " animations");
  return loaded;
}

int forEachModel(const std::vector<std::string>& models, const std::function<int(const std::string&)>& run) {
  if (models.size() == 1) return run(models[0]);
  int worst = kExitOk;
  for (const std::string& model : models) {
    int code = kExitOk;
    try {
      code = run(model);
    } catch (const InputError& e) {
      std::cout.flush();  // the reports before come first
      std::cerr << inputErrorLine(e) << "\n";
      code = kExitBadInput;
    }
    worst = std::max(worst, code);
  }
  return worst;
}

}  // namespace quatview
