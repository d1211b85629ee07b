#pragma once
// The engine-neutral scene: plain structs linked by index, validated, ready to upload. Nothing here
// knows about glTF or OpenGL; the loader (gltf_loader.h) is the only producer.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "core/framing.h"

namespace quatview {

// Axis-aligned box in scene units; empty until a point is added.
struct Bounds {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};
  bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

// Texture wrap and filter values are the glTF (= OpenGL) enum numbers.
struct Sampler {
  int magFilter = 0x2601;  // GL_LINEAR
  int minFilter = 0x2703;  // GL_LINEAR_MIPMAP_LINEAR
  int wrapS = 0x2901;      // GL_REPEAT
  int wrapT = 0x2901;
};

// An sRGB-encoded RGBA8 image with its sampler, rows top first as glTF stores them.
struct Texture {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  Sampler sampler;
};

enum class AlphaMode { Opaque, Mask, Blend };

// The subset of a glTF material the renderer uses so far.
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA, 0-1
  int baseColorTexture = -1;        // index into Scene::textures, -1 for none
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
};

// A triangle list. Non-indexed when `indices` is empty; every index is < positions.size().
struct Primitive {
  std::vector<glm::vec3> positions;  // object space
  std::vector<glm::vec3> normals;    // unit, one per position (generated flat when the file has none)
  std::vector<glm::vec2> texcoords;  // TEXCOORD_0, one per position, or empty
  std::vector<std::uint32_t> indices;
  int material = -1;                  // index into Scene::materials, -1 for the glTF default material
  std::size_t sourceVertexCount = 0;  // POSITION count in the file (before flat normals split vertices)
  std::size_t triangleCount() const { return (indices.empty() ? positions.size() : indices.size()) / 3; }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

struct Node {
  std::string name;
  glm::mat4 local{1.0f};  // T * R * S, or the node's matrix
  glm::mat4 world{1.0f};  // at the rest pose
  int mesh = -1;          // index into Scene::meshes
  std::vector<int> children;
};

// What a file holds beyond the drawn scene, for `quatview info`.
struct SceneStats {
  std::size_t sceneCount = 0;
  std::size_t animationCount = 0;
  std::size_t skippedPrimitives = 0;  // not drawn: points, lines or no POSITION
};

struct Scene {
  std::string name;     // of the glTF scene drawn
  int sceneIndex = -1;  // which glTF scene, -1 when the file has none and all root nodes are drawn
  std::vector<Node> nodes;
  std::vector<int> roots;  // nodes of the drawn scene
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  SceneStats stats;
  Bounds bounds;                  // of every drawn triangle at the rest pose, world space
  BoundingSphere boundingSphere;  // centred on `bounds`, enclosing every drawn vertex

  // Nodes of the drawn scene that carry a mesh, in traversal order.
  std::vector<int> drawnNodes;
  std::size_t drawnVertexCount() const;
  std::size_t drawnTriangleCount() const;
};

}  // namespace quatview
