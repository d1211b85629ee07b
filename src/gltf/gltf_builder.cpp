// The builder's entry: the steps in their order, the drawn scene's roots, the extensions named, and the
// rest framing (pose.h).
#include <algorithm>

#include "core/error.h"
#include "gltf/extensions.h"
#include "gltf/gltf_builder.h"
#include "scene/pose.h"

namespace quatview {

void charge(BuildContext& ctx, Budget budget, std::uint64_t amount, const std::string& where, const std::string& what) {
  constexpr std::uint64_t LoadLimits::*kLimits[] = {&LoadLimits::vertices, &LoadLimits::indices, &LoadLimits::triangles,
                                                    &LoadLimits::drawCalls, &LoadLimits::imageBytes};
  const auto index = static_cast<std::size_t>(budget);
  const std::uint64_t limit = ctx.options.limits.*kLimits[index];
  std::uint64_t& used = ctx.spent[index];
  if (amount > limit || used > limit - amount) {
    const auto row = std::find_if(loadLimitTable().begin(), loadLimitTable().end(),
                                  [&](const LoadLimit& l) { return l.field == kLimits[index]; });
    const std::string name = row->name;
    fail(ctx, where,
         what + " would take the model past the limit of " + std::to_string(limit) + " " + name + " (--limit " + name +
             "=N raises it)");
  }
  used += amount;
}

namespace {

void listExtensions(BuildContext& ctx, Scene& scene) {
  for (const std::string& name : ctx.model.extensionsUsed) {
    ExtensionUse use;
    use.name = name;
    use.required = std::find(ctx.model.extensionsRequired.begin(), ctx.model.extensionsRequired.end(), name) !=
                   ctx.model.extensionsRequired.end();
    use.drawn = isDrawnExtension(name);
    use.decoded = isDecodedExtension(name);
    if (!use.drawn)
      warn(ctx, "extensionsUsed", "the file uses " + name + ", which quatview does not draw; drawn without it");
    scene.extensions.push_back(std::move(use));
  }
}

}  // namespace

Scene buildScene(const std::string& path, tinygltf::Model& model, const LoadOptions& options, const CheckedFacts& facts,
                 std::uint64_t decodedImageBytes, std::vector<std::string>& warnings) {
  BuildContext ctx{path, model, options, facts, AccessorReader(path, model), warnings, {}, {}};
  ctx.spent[static_cast<std::size_t>(Budget::ImageBytes)] = decodedImageBytes;
  Scene scene;
  buildNodes(ctx, scene);
  for (const tinygltf::Scene& s : ctx.model.scenes) scene.scenes.push_back({s.name, s.nodes});
  scene.sceneIndex = chooseScene(ctx);
  if (scene.sceneIndex >= 0) {
    const tinygltf::Scene& source = ctx.model.scenes[static_cast<std::size_t>(scene.sceneIndex)];
    scene.name = source.name;
    for (std::size_t i = 0; i < source.nodes.size(); ++i) {
      const int root = source.nodes[i];
      if (root < 0 || root >= static_cast<int>(scene.nodes.size()))
        fail(ctx, indexed("scenes", scene.sceneIndex) + ".nodes[" + std::to_string(i) + "]",
             "node index " + std::to_string(root) + " is out of range");
      scene.roots.push_back(root);
    }
  } else {
    // No scene at all: draw every node that is nobody's child.
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
      if (scene.nodes[i].parent < 0) scene.roots.push_back(static_cast<int>(i));
  }
  traverse(ctx, scene);
  chargeDrawing(ctx, scene);
  buildInstances(ctx, scene);

  // Materials first: a primitive's generated tangents follow its material's textures.
  for (int i = 0; i < static_cast<int>(ctx.model.materials.size()); ++i)
    scene.materials.push_back(buildMaterial(ctx, i));
  // Only meshes the drawn scene uses are read; the others keep their slot, empty.
  scene.meshes.resize(ctx.model.meshes.size());
  std::vector<bool> built(ctx.model.meshes.size(), false);
  for (int n : scene.drawnNodes) {
    const auto m = static_cast<std::size_t>(scene.nodes[static_cast<std::size_t>(n)].mesh);
    if (!built[m]) scene.meshes[m] = buildMesh(ctx, static_cast<int>(m), scene.materials, scene.stats);
    built[m] = true;
  }
  for (int i = 0; i < static_cast<int>(ctx.model.textures.size()); ++i)
    scene.textures.push_back(buildTexture(ctx, i, scene.textures));
  buildSkins(ctx, scene);
  buildCameras(ctx, scene);
  buildLights(ctx, scene);
  buildAnimations(ctx, scene);
  buildVariants(ctx, scene);
  listExtensions(ctx, scene);
  scene.framing = poseFraming(scene, restPose(scene));
  if (scene.framing.bounds.empty()) warn(ctx, "scene", "nothing to draw: no vertices in the scene");
  return scene;
}

}  // namespace quatview
