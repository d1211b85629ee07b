#pragma once
// Turns a validated tinygltf::Model into a Scene; every error names the file and the place. Private to
// the loader. One entry, buildScene; its steps are free functions over a BuildContext, one file per
// concern: gltf_builder.cpp (the entry: the drawn scene's roots, the extensions named, the rest framing
// from pose.h), gltf_nodes.cpp (nodes, the traversal, instancing, skins, cameras, lights),
// gltf_mesh.cpp (primitives: vertex streams, morph targets, modes), gltf_material.cpp (materials, their
// texture slots and extensions, variants), gltf_texture.cpp (textures and samplers) and
// gltf_animation.cpp.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/gltf_accessors.h"
#include "gltf/gltf_checks.h"
#include "gltf/load_options.h"
#include "scene/scene.h"

namespace quatview {

// facts: what the pre-pass decided (gltf_checks.h). decodedImageBytes: what decoding the images already
// took of --limit image-bytes. Warnings are appended to `warnings`; an error throws InputError.
Scene buildScene(const std::string& path, tinygltf::Model& model, const LoadOptions& options, const CheckedFacts& facts,
                 std::uint64_t decodedImageBytes, std::vector<std::string>& warnings);

// The --limit budgets the builder spends (load_options.h).
enum class Budget : std::uint8_t { Vertices, Indices, Triangles, DrawCalls, ImageBytes };
inline constexpr std::size_t kBudgetCount = static_cast<std::size_t>(Budget::ImageBytes) + 1;

// What the steps share: the model read, the options, what is spent of the budgets, the warnings.
struct BuildContext {
  const std::string& path;
  tinygltf::Model& model;  // image pixels are moved out of it into the Scene
  const LoadOptions& options;
  const CheckedFacts& facts;
  AccessorReader accessors;
  std::vector<std::string>& warnings;
  std::array<std::uint64_t, kBudgetCount> spent{};  // of each Budget so far
  std::vector<int> imageTexture;                    // per image: the first texture that converted it, or -1
};

[[noreturn]] inline void fail(const BuildContext& ctx, const std::string& where, const std::string& reason) {
  ctx.accessors.fail(where, reason);
}
inline void warn(BuildContext& ctx, const std::string& where, const std::string& reason) {
  ctx.warnings.push_back(where + ": " + reason);
}
// Adds `amount` to what is spent of `budget`, refusing (before anything is allocated) past its limit.
void charge(BuildContext& ctx, Budget budget, std::uint64_t amount, const std::string& where, const std::string& what);

// gltf_nodes.cpp
void buildNodes(const BuildContext& ctx, Scene& scene);
int chooseScene(const BuildContext& ctx);
void traverse(const BuildContext& ctx, Scene& scene);
void chargeDrawing(BuildContext& ctx, const Scene& scene);
// EXT_mesh_gpu_instancing: each drawn node's instance transforms and custom attributes.
void buildInstances(const BuildContext& ctx, Scene& scene);
void buildSkins(const BuildContext& ctx, Scene& scene);
void buildCameras(const BuildContext& ctx, Scene& scene);
void buildLights(const BuildContext& ctx, Scene& scene);

// gltf_mesh.cpp
Mesh buildMesh(BuildContext& ctx, int meshIndex, const std::vector<Material>& materials, SceneStats& stats);

// gltf_material.cpp
Material buildMaterial(const BuildContext& ctx, int index);
std::size_t variantCount(const BuildContext& ctx);  // KHR_materials_variants: the file's variants
void buildVariants(const BuildContext& ctx, Scene& scene);

// gltf_texture.cpp
// `built`: the textures before `index`; one that shows the same image lends its pixels.
Texture buildTexture(BuildContext& ctx, int index, const std::vector<Texture>& built);

// gltf_animation.cpp
void buildAnimations(BuildContext& ctx, Scene& scene);

}  // namespace quatview
