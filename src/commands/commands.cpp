// What the commands share: loading a model with its warnings.
#include "commands/commands.h"

#include "core/error.h"
#include "core/files.h"
#include "scene/gltf_loader.h"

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

}  // namespace quatview
