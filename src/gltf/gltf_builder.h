#pragma once
// Turns a validated tinygltf::Model into a Scene; every error names the file and the place. Private to
// the loader: gltf_builder.cpp (nodes, scenes, skins, cameras, lights, animations; the rest framing from pose.h),
// gltf_mesh.cpp (primitives: vertex streams, morph targets, modes) and gltf_material.cpp (materials,
// textures and their extensions).
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "gltf/gltf_accessors.h"
#include "gltf/load_options.h"
#include "scene/scene.h"

namespace quatview {

class SceneBuilder {
 public:
  // decodedImageBytes: what decoding the images already took of --limit image-bytes.
  SceneBuilder(const std::string& path, tinygltf::Model& model, const LoadOptions& options,
               std::uint64_t decodedImageBytes, std::vector<std::string>& warnings)
      : path_(path),
        model_(model),
        options_(options),
        limits_(options.limits),
        accessors_(path, model),
        warnings_(warnings),
        imageBytes_(decodedImageBytes) {}

  Scene build();

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const { accessors_.fail(where, reason); }
  void warn(const std::string& where, const std::string& reason) { warnings_.push_back(where + ": " + reason); }
  // Adds `amount` to `used`, refusing (before anything is allocated) past the limit named `name`.
  void charge(std::uint64_t& used, std::uint64_t limit, std::uint64_t amount, const char* name,
              const std::string& where, const std::string& what) const;

  // gltf_builder.cpp
  Transform restTransform(const tinygltf::Node& node, int index) const;
  void buildNodes(Scene& scene);
  int chooseScene() const;
  void traverse(Scene& scene);
  void chargeDrawing(const Scene& scene);
  // EXT_mesh_gpu_instancing: the node's instance count from its accessors' counts (1 without the
  // extension), before anything is read; then its transforms and custom attributes.
  std::uint64_t instanceCount(int node) const;
  void buildInstances(Scene& scene);
  void buildSkins(Scene& scene);
  void buildCameras(Scene& scene);
  void buildLights(Scene& scene);
  void buildAnimations(Scene& scene);
  // A KHR_animation_pointer channel into `channel`: false for a pointer quatview does not draw (the pre-pass
  // warned of it).
  bool pointerChannel(const tinygltf::AnimationChannel& source, AnimationChannel& channel) const;
  void listExtensions(Scene& scene);

  // gltf_mesh.cpp
  Mesh buildMesh(int meshIndex, const std::vector<Material>& materials, SceneStats& stats);
  bool buildPrimitive(const tinygltf::Primitive& source, const std::vector<Material>& materials,
                      const std::string& where, Primitive& out);
  void readVariantMappings(const tinygltf::Primitive& source, const std::string& where, Primitive& out) const;
  std::size_t variantCount() const;  // KHR_materials_variants: the file's variants
  void buildVariants(Scene& scene) const;
  VertexStream readStream(int accessor, Attribute attribute, int set, std::size_t vertexCount,
                          const std::string& where) const;
  std::vector<MorphTarget> readTargets(const tinygltf::Primitive& source, std::size_t vertexCount,
                                       const std::string& where) const;

  // gltf_material.cpp
  Material buildMaterial(int index) const;
  TextureRef textureRef(const tinygltf::ExtensionMap& extensions, int texture, int texCoord, ColorSpace space,
                        const std::string& where) const;
  Texture buildTexture(int index, const std::vector<Texture>& built);

  const std::string& path_;
  tinygltf::Model& model_;  // image pixels are moved out of it into the Scene
  const LoadOptions& options_;
  const LoadLimits& limits_;
  AccessorReader accessors_;
  std::vector<std::string>& warnings_;
  std::uint64_t vertices_ = 0, indices_ = 0, triangles_ = 0, drawCalls_ = 0, imageBytes_;
  std::vector<int> imageTexture_;  // per image: the first texture that converted it, or -1
};

}  // namespace quatview
