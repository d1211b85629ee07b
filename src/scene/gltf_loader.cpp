#include "scene/gltf_loader.h"

#include <png.h>
#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

// A private copy of stb_image (the same libstb-dev header tinygltf decodes with), used only to read
// an image's header (stbi_info_from_memory) so its size is checked before tinygltf decodes it.
#define STB_IMAGE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STBI_NO_STDIO
#include <stb/stb_image.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/rotation.h"
#include "scene/geometry.h"
#include "scene/gltf_checks.h"
#include "scene/model_source.h"
#include "scene/png_decode.h"

namespace quatview {
namespace {

// Images are decoded by tinygltf (stb_image) while it parses; a few bytes of PNG or JPEG header can
// ask for gigabytes. Checked from the header before decoding: each side, and the decoded bytes of all
// images together against --limit image-bytes (RGBA, as tinygltf stores them; 16-bit and HDR images
// count two and four bytes per channel).
constexpr int kMaxImageSide = 8192;

// tinygltf turns JSON "extras" and "extensions" into its own Value recursively, so deep nesting
// overflows the stack. glTF itself nests about six levels deep.
constexpr int kMaxJsonDepth = 128;

std::string indexed(const char* array, int index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

std::string componentTypeName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return std::to_string(type);
  }
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return std::to_string(type);
  }
}

// tinygltf's messages can span several lines; the CLI promises one.
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// Converts one stored component to float, applying the glTF rules for normalized integers.
float componentToFloat(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const auto v = static_cast<float>(*p);  // every 8- and 16-bit integer is exact in a float
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<float>(static_cast<signed char>(*p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      const auto v = static_cast<float>(u);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t i;
      std::memcpy(&i, p, 2);
      const auto v = static_cast<float>(i);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    default: {  // UNSIGNED_INT: not allowed for float attributes, callers reject it first
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<float>(v);
    }
  }
}

std::uint32_t componentToIndex(const unsigned char* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Turns a validated tinygltf::Model into a Scene; every error names the file and the place.
class SceneBuilder {
 public:
  // decodedImageBytes: what decoding the images already took of --limit image-bytes.
  SceneBuilder(const std::string& path, tinygltf::Model& model, const LoadLimits& limits,
               std::uint64_t decodedImageBytes, std::vector<std::string>& warnings)
      : path_(path), model_(model), limits_(limits), warnings_(warnings), imageBytes_(decodedImageBytes) {}

  Scene build();

 private:
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InputError(path_, where, reason);
  }
  void warn(const std::string& where, const std::string& reason) { warnings_.push_back(where + ": " + reason); }

  // The bytes of one accessor element `i` are at data + i * stride, for i < count.
  struct ElementSpan {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
  };
  ElementSpan checkedSpan(int bufferViewIndex, std::size_t byteOffset, std::size_t count, std::size_t elementSize,
                          bool useViewStride, const std::string& owner, const std::string& where) const;
  const tinygltf::Accessor& accessorAt(int index, const std::string& where) const;
  std::vector<float> readFloats(int accessorIndex, int type, const std::vector<int>& componentTypes,
                                bool requireNormalizedInts, const std::string& where) const;
  std::vector<std::uint32_t> readIndices(int accessorIndex, const std::string& where);
  void applySparse(const tinygltf::Accessor& accessor, int accessorIndex, std::size_t components,
                   std::vector<float>& out, const std::string& where) const;

  glm::mat4 localMatrix(const tinygltf::Node& node, int index);
  void buildNodes(Scene& scene);
  void traverse(Scene& scene);
  Mesh buildMesh(int meshIndex, SceneStats& stats);
  bool buildPrimitive(const tinygltf::Primitive& source, const std::string& where, Primitive& out);
  Material buildMaterial(int index) const;
  Texture buildTexture(int index, const std::vector<Texture>& built);
  void computeBounds(Scene& scene);
  // Adds `amount` to `used`, refusing (before anything is allocated) past the limit named `name`.
  void charge(std::uint64_t& used, std::uint64_t limit, std::uint64_t amount, const char* name,
              const std::string& where, const std::string& what) const;
  // Draw calls and triangles of the whole drawn scene, from the accessors' counts, before any is read.
  void chargeDrawing(const Scene& scene);

  const std::string& path_;
  tinygltf::Model& model_;  // image pixels are moved out of it into the Scene
  const LoadLimits& limits_;
  std::vector<std::string>& warnings_;
  std::uint64_t vertices_ = 0, indices_ = 0, triangles_ = 0, drawCalls_ = 0, imageBytes_;
  std::vector<int> imageTexture_;  // per image: the first texture that converted it, or -1
};

void SceneBuilder::charge(std::uint64_t& used, std::uint64_t limit, std::uint64_t amount, const char* name,
                          const std::string& where, const std::string& what) const {
  if (amount > limit || used > limit - amount)
    fail(where, what + " would take the model past the limit of " + std::to_string(limit) + " " + name + " (--limit " +
                    name + "=N raises it)");
  used += amount;
}

void SceneBuilder::chargeDrawing(const Scene& scene) {
  for (int n : scene.drawnNodes) {
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(scene.nodes[n].mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string where = indexed("meshes", scene.nodes[n].mesh) + ".primitives[" + std::to_string(p) + "]";
      const int mode = primitive.mode < 0 ? kTriangles : primitive.mode;
      if (mode < kTriangles || mode > kTriangleFan) continue;  // points and lines are skipped
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) continue;
      const int counted = primitive.indices >= 0 ? primitive.indices : position->second;
      if (counted < 0 || static_cast<std::size_t>(counted) >= model_.accessors.size()) continue;
      const std::string by = " (drawn by " + indexed("nodes", n) + ")";
      charge(drawCalls_, limits_.drawCalls, 1, "draw-calls", where, "drawing it" + by);
      const std::uint64_t triangles = triangleCount(mode, model_.accessors[counted].count);
      charge(triangles_, limits_.triangles, triangles, "triangles", where,
             "its " + std::to_string(triangles) + " triangles" + by);
    }
  }
}

const tinygltf::Accessor& SceneBuilder::accessorAt(int index, const std::string& where) const {
  if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
    fail(where, "accessor index " + std::to_string(index) + " is out of range (the file has " +
                    std::to_string(model_.accessors.size()) + " accessors)");
  return model_.accessors[index];
}

SceneBuilder::ElementSpan SceneBuilder::checkedSpan(int bufferViewIndex, std::size_t byteOffset, std::size_t count,
                                                    std::size_t elementSize, bool useViewStride,
                                                    const std::string& owner, const std::string& where) const {
  if (bufferViewIndex < 0 || static_cast<std::size_t>(bufferViewIndex) >= model_.bufferViews.size())
    fail(where, owner + ": bufferView " + std::to_string(bufferViewIndex) + " is out of range (the file has " +
                    std::to_string(model_.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model_.bufferViews[bufferViewIndex];
  const std::string viewName = indexed("bufferViews", bufferViewIndex);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
    fail(where, viewName + ": buffer " + std::to_string(view.buffer) + " is out of range");
  const tinygltf::Buffer& buffer = model_.buffers[view.buffer];
  const std::size_t bufferSize = buffer.data.size();
  if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
    fail(where, viewName + " (bytes " + std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                    ") runs past the end of " + indexed("buffers", view.buffer) + " (" + std::to_string(bufferSize) +
                    " bytes)");
  // Sparse storage is always tightly packed; vertex attributes may be interleaved.
  const std::size_t stride = useViewStride && view.byteStride > 0 ? view.byteStride : elementSize;
  if (stride < elementSize)
    fail(where, viewName + ": byteStride " + std::to_string(stride) + " is smaller than an element (" +
                    std::to_string(elementSize) + " bytes)");
  if (count > 0) {
    // Overflow-safe form of byteOffset + stride * (count - 1) + elementSize <= byteLength.
    const std::size_t length = view.byteLength;
    const bool fits = byteOffset <= length && elementSize <= length - byteOffset &&
                      (count - 1) <= (length - byteOffset - elementSize) / stride;
    if (!fits)
      fail(where, owner + " (offset " + std::to_string(byteOffset) + ", " + std::to_string(count) + " elements of " +
                      std::to_string(elementSize) + " bytes, stride " + std::to_string(stride) +
                      ") runs past the end of " + viewName + " (" + std::to_string(length) + " bytes)");
  }
  return {buffer.data.data() + view.byteOffset + byteOffset, stride};
}

std::vector<float> SceneBuilder::readFloats(int accessorIndex, int type, const std::vector<int>& componentTypes,
                                            bool requireNormalizedInts, const std::string& where) const {
  const tinygltf::Accessor& accessor = accessorAt(accessorIndex, where);
  const std::string name = indexed("accessors", accessorIndex);
  if (accessor.type != type)
    fail(where, name + " has type " + typeName(accessor.type) + "; expected " + typeName(type));
  if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) == componentTypes.end()) {
    std::string allowed;
    for (int t : componentTypes) allowed += (allowed.empty() ? "" : " or ") + componentTypeName(t);
    fail(where, name + " has componentType " + componentTypeName(accessor.componentType) + " (" +
                    std::to_string(accessor.componentType) + "); expected " + allowed);
  }
  if (requireNormalizedInts && accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized)
    fail(where, name + " has integer components but is not normalized");

  const std::size_t components = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(accessor.type));
  const std::size_t componentSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
  const std::size_t count = accessor.count;
  std::vector<float> out;
  if (accessor.bufferView < 0) {
    // No bufferView: all zeros (then maybe sparse).
    out.assign(count * components, 0.0f);
  } else {
    const ElementSpan span =
        checkedSpan(accessor.bufferView, accessor.byteOffset, count, components * componentSize, true, name, where);
    out.resize(count * components);
    for (std::size_t i = 0; i < count; ++i) {
      const unsigned char* element = span.data + i * span.stride;
      for (std::size_t c = 0; c < components; ++c)
        out[i * components + c] =
            componentToFloat(element + c * componentSize, accessor.componentType, accessor.normalized);
    }
  }
  if (accessor.sparse.isSparse) applySparse(accessor, accessorIndex, components, out, where);
  return out;
}

void SceneBuilder::applySparse(const tinygltf::Accessor& accessor, int accessorIndex, std::size_t components,
                               std::vector<float>& out, const std::string& where) const {
  const std::string name = indexed("accessors", accessorIndex) + ".sparse";
  const auto& sparse = accessor.sparse;
  if (sparse.count < 0 || static_cast<std::size_t>(sparse.count) > accessor.count)
    fail(where, name + ".count " + std::to_string(sparse.count) + " is out of range");
  const auto count = static_cast<std::size_t>(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(where, name + ".indices has componentType " + componentTypeName(indexType));
  const std::size_t indexSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(indexType)));
  const std::size_t componentSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
  const ElementSpan indices =
      checkedSpan(sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset), count, indexSize,
                  false, name + ".indices", where);
  const ElementSpan values = checkedSpan(sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset),
                                         count, components * componentSize, false, name + ".values", where);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t target = componentToIndex(indices.data + i * indices.stride, indexType);
    if (target >= accessor.count)
      fail(where, name + ".indices: index " + std::to_string(target) + " is out of range (count " +
                      std::to_string(accessor.count) + ")");
    for (std::size_t c = 0; c < components; ++c)
      out[target * components + c] = componentToFloat(values.data + i * values.stride + c * componentSize,
                                                      accessor.componentType, accessor.normalized);
  }
}

std::vector<std::uint32_t> SceneBuilder::readIndices(int accessorIndex, const std::string& where) {
  const tinygltf::Accessor& accessor = accessorAt(accessorIndex, where);
  const std::string name = indexed("accessors", accessorIndex);
  if (accessor.type != TINYGLTF_TYPE_SCALAR)
    fail(where, name + " has type " + typeName(accessor.type) + "; indices must be SCALAR");
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(where, name + " has componentType " + componentTypeName(type) +
                    "; indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  if (accessor.bufferView < 0 || accessor.sparse.isSparse)
    fail(where, name + ": index accessors must have a bufferView and no sparse storage");
  const std::size_t size =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type)));
  const ElementSpan span =
      checkedSpan(accessor.bufferView, accessor.byteOffset, accessor.count, size, false, name, where);
  charge(indices_, limits_.indices, accessor.count, "indices", where,
         "its " + std::to_string(accessor.count) + " indices");
  std::vector<std::uint32_t> out(accessor.count);
  for (std::size_t i = 0; i < accessor.count; ++i) out[i] = componentToIndex(span.data + i * span.stride, type);
  return out;
}

glm::mat4 SceneBuilder::localMatrix(const tinygltf::Node& node, int index) {
  const std::string where = indexed("nodes", index);
  auto finite = [](const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !finite(node.matrix)) fail(where + ".matrix", "must be 16 finite numbers");
    glm::dmat4 m = glm::make_mat4(node.matrix.data());  // glTF and GLM are both column-major
    return glm::mat4(m);
  }
  glm::mat4 t(1.0f), r(1.0f), s(1.0f);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !finite(node.translation))
      fail(where + ".translation", "must be 3 finite numbers");
    t = glm::translate(glm::mat4(1.0f), glm::vec3(glm::make_vec3(node.translation.data())));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !finite(node.rotation)) fail(where + ".rotation", "must be 4 finite numbers");
    const glm::quat q = quatFromGltf(node.rotation.data());
    const auto unit = normalizedRotation(q);
    if (!unit) fail(where + ".rotation", "is a zero quaternion");
    r = glm::mat4_cast(*unit);
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !finite(node.scale)) fail(where + ".scale", "must be 3 finite numbers");
    s = glm::scale(glm::mat4(1.0f), glm::vec3(glm::make_vec3(node.scale.data())));
  }
  return t * r * s;  // glTF: T * R * S
}

void SceneBuilder::buildNodes(Scene& scene) {
  const int count = static_cast<int>(model_.nodes.size());
  scene.nodes.resize(model_.nodes.size());
  for (int i = 0; i < count; ++i) {
    const tinygltf::Node& source = model_.nodes[i];
    Node& node = scene.nodes[i];
    node.name = source.name;
    node.local = localMatrix(source, i);
    if (source.mesh >= static_cast<int>(model_.meshes.size()) || source.mesh < -1)
      fail(indexed("nodes", i) + ".mesh", "mesh index " + std::to_string(source.mesh) +
                                              " is out of range (the file has " + std::to_string(model_.meshes.size()) +
                                              " meshes)");
    node.mesh = source.mesh;
    for (std::size_t c = 0; c < source.children.size(); ++c) {
      const int child = source.children[c];
      if (child < 0 || child >= count)
        fail(indexed("nodes", i) + ".children[" + std::to_string(c) + "]", "node index " + std::to_string(child) +
                                                                               " is out of range (the file has " +
                                                                               std::to_string(count) + " nodes)");
      node.children.push_back(child);
    }
  }
}

// Depth-first from the roots without recursion (a hostile file can nest deeply), rejecting cycles and
// nodes with two parents, which glTF forbids and tinygltf does not check.
void SceneBuilder::traverse(Scene& scene) {
  enum class State { Unvisited, OnPath, Done };
  std::vector<State> state(scene.nodes.size(), State::Unvisited);
  struct Frame {
    int node;
    std::size_t nextChild;
  };
  for (int root : scene.roots) {
    if (state[root] != State::Unvisited)
      fail(indexed("scenes", scene.sceneIndex) + ".nodes", "node " + std::to_string(root) + " is listed twice");
    scene.nodes[root].world = scene.nodes[root].local;
    std::vector<Frame> stack{{root, 0}};
    state[root] = State::OnPath;
    if (scene.nodes[root].mesh >= 0) scene.drawnNodes.push_back(root);
    while (!stack.empty()) {
      Frame& frame = stack.back();
      const Node& node = scene.nodes[frame.node];
      if (frame.nextChild == node.children.size()) {
        state[frame.node] = State::Done;
        stack.pop_back();
        continue;
      }
      const int child = node.children[frame.nextChild++];
      const std::string where = indexed("nodes", frame.node) + ".children";
      if (state[child] == State::OnPath)
        fail(where, "node " + std::to_string(child) + " is its own ancestor (a cycle)");
      if (state[child] == State::Done) fail(where, "node " + std::to_string(child) + " has more than one parent");
      scene.nodes[child].world = node.world * scene.nodes[child].local;
      state[child] = State::OnPath;
      if (scene.nodes[child].mesh >= 0) scene.drawnNodes.push_back(child);
      stack.push_back({child, 0});
    }
  }
}

std::vector<glm::vec3> toVec3(const std::vector<float>& f) {
  std::vector<glm::vec3> out(f.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return out;
}

bool SceneBuilder::buildPrimitive(const tinygltf::Primitive& source, const std::string& where, Primitive& out) {
  const int mode = source.mode < 0 ? kTriangles : source.mode;
  if (mode < 0 || mode > kTriangleFan)
    fail(where + ".mode", "mode " + std::to_string(mode) + " is not a glTF primitive mode (0-6)");
  if (mode < kTriangles) {
    warn(where + ".mode", "points and lines are not drawn yet; primitive skipped");
    return false;
  }
  const auto attribute = [&](const char* semantic) {
    const auto it = source.attributes.find(semantic);
    return it == source.attributes.end() ? -1 : it->second;
  };
  const int position = attribute("POSITION");
  if (position < 0) {  // the spec: skip a primitive without positions
    warn(where + ".attributes", "has no POSITION; primitive skipped");
    return false;
  }
  const std::string positionWhere = where + ".attributes.POSITION";
  // Every use of an accessor counts: primitives sharing one large accessor multiply it.
  const std::uint64_t positionCount = accessorAt(position, positionWhere).count;
  charge(vertices_, limits_.vertices, positionCount, "vertices", positionWhere,
         "its " + std::to_string(positionCount) + " vertices");
  out.positions =
      toVec3(readFloats(position, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false, positionWhere));
  for (std::size_t i = 0; i < out.positions.size(); ++i)
    if (!std::isfinite(out.positions[i].x) || !std::isfinite(out.positions[i].y) || !std::isfinite(out.positions[i].z))
      fail(positionWhere, "vertex " + std::to_string(i) + " is not finite");
  const std::size_t vertexCount = out.positions.size();
  out.sourceVertexCount = vertexCount;

  if (const int normal = attribute("NORMAL"); normal >= 0) {
    const std::string normalWhere = where + ".attributes.NORMAL";
    out.normals = toVec3(readFloats(normal, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false, normalWhere));
    if (out.normals.size() != vertexCount)
      fail(normalWhere,
           "has " + std::to_string(out.normals.size()) + " elements but POSITION has " + std::to_string(vertexCount));
    for (glm::vec3& n : out.normals) {
      const float length = glm::length(n);
      n = std::isfinite(length) && length > 0 ? n / length : glm::vec3(0, 0, 1);
    }
  }
  if (const int texcoord = attribute("TEXCOORD_0"); texcoord >= 0) {
    const std::string uvWhere = where + ".attributes.TEXCOORD_0";
    const std::vector<float> uv = readFloats(
        texcoord, TINYGLTF_TYPE_VEC2,
        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
        true, uvWhere);
    if (uv.size() / 2 != vertexCount)
      fail(uvWhere,
           "has " + std::to_string(uv.size() / 2) + " elements but POSITION has " + std::to_string(vertexCount));
    out.texcoords.resize(vertexCount);
    for (std::size_t i = 0; i < vertexCount; ++i) out.texcoords[i] = {uv[2 * i], uv[2 * i + 1]};
  }

  if (source.indices >= 0) {
    const std::string indicesWhere = where + ".indices";
    out.indices = readIndices(source.indices, indicesWhere);
    for (std::size_t i = 0; i < out.indices.size(); ++i)
      if (out.indices[i] >= vertexCount)
        fail(indicesWhere, "index " + std::to_string(out.indices[i]) + " at position " + std::to_string(i) +
                               " is out of range (POSITION has " + std::to_string(vertexCount) + " vertices)");
  }
  if (mode != kTriangles) {
    const std::uint64_t corners = out.indices.empty() ? vertexCount : out.indices.size();
    charge(indices_, limits_.indices, 3 * triangleCount(mode, corners), "indices", where,
           "expanding its strip or fan to " + std::to_string(triangleCount(mode, corners)) + " triangles");
    std::vector<std::uint32_t> sequence = out.indices;
    if (sequence.empty())
      for (std::uint32_t i = 0; i < vertexCount; ++i) sequence.push_back(i);
    out.indices = triangulate(mode, sequence);
  }
  const std::size_t corners = out.indices.empty() ? vertexCount : out.indices.size();
  if (corners % 3 != 0) {
    warn(where, std::to_string(corners % 3) + " trailing vertices do not make a triangle; ignored");
    if (out.indices.empty()) {
      for (std::uint32_t i = 0; i < corners - corners % 3; ++i) out.indices.push_back(i);
    } else {
      out.indices.resize(corners - corners % 3);
    }
  }
  if (out.normals.empty()) {
    const std::uint64_t flatCorners = out.indices.empty() ? out.positions.size() : out.indices.size();
    charge(vertices_, limits_.vertices, flatCorners, "vertices", where,
           "flat normals for its " + std::to_string(flatCorners / 3) + " triangles");
    generateFlatNormals(out);
  }

  if (source.material >= static_cast<int>(model_.materials.size()) || source.material < -1)
    fail(where + ".material", "material index " + std::to_string(source.material) + " is out of range (the file has " +
                                  std::to_string(model_.materials.size()) + " materials)");
  out.material = source.material;
  return true;
}

Mesh SceneBuilder::buildMesh(int meshIndex, SceneStats& stats) {
  const tinygltf::Mesh& source = model_.meshes[meshIndex];
  Mesh mesh;
  mesh.name = source.name;
  for (std::size_t p = 0; p < source.primitives.size(); ++p) {
    Primitive primitive;
    if (buildPrimitive(source.primitives[p], indexed("meshes", meshIndex) + ".primitives[" + std::to_string(p) + "]",
                       primitive))
      mesh.primitives.push_back(std::move(primitive));
    else
      ++stats.skippedPrimitives;
  }
  return mesh;
}

Material SceneBuilder::buildMaterial(int index) const {
  const tinygltf::Material& source = model_.materials[index];
  const std::string where = indexed("materials", index);
  Material material;
  material.name = source.name;
  const auto& factor = source.pbrMetallicRoughness.baseColorFactor;
  if (factor.size() != 4) fail(where + ".pbrMetallicRoughness.baseColorFactor", "must have 4 numbers");
  material.baseColorFactor = glm::vec4(glm::make_vec4(factor.data()));
  const int texture = source.pbrMetallicRoughness.baseColorTexture.index;
  if (texture >= static_cast<int>(model_.textures.size()) || texture < -1)
    fail(where + ".pbrMetallicRoughness.baseColorTexture.index",
         "texture index " + std::to_string(texture) + " is out of range (the file has " +
             std::to_string(model_.textures.size()) + " textures)");
  material.baseColorTexture = texture;
  if (source.alphaMode == "MASK")
    material.alphaMode = AlphaMode::Mask;
  else if (source.alphaMode == "BLEND")
    material.alphaMode = AlphaMode::Blend;
  else if (source.alphaMode != "OPAQUE" && !source.alphaMode.empty())
    fail(where + ".alphaMode", "\"" + source.alphaMode + "\" is not OPAQUE, MASK or BLEND");
  material.alphaCutoff = static_cast<float>(source.alphaCutoff);
  material.doubleSided = source.doubleSided;
  return material;
}

// `built`: the textures before `index`; one that shows the same image lends its pixels.
Texture SceneBuilder::buildTexture(int index, const std::vector<Texture>& built) {
  const tinygltf::Texture& source = model_.textures[index];
  const std::string where = indexed("textures", index);
  Texture texture;
  texture.name = source.name;
  if (source.sampler >= static_cast<int>(model_.samplers.size()))
    fail(where + ".sampler", "sampler index " + std::to_string(source.sampler) + " is out of range");
  if (source.sampler >= 0) {
    const tinygltf::Sampler& s = model_.samplers[source.sampler];
    if (s.magFilter > 0) texture.sampler.magFilter = s.magFilter;
    if (s.minFilter > 0) texture.sampler.minFilter = s.minFilter;
    texture.sampler.wrapS = s.wrapS;
    texture.sampler.wrapT = s.wrapT;
  }
  if (source.source < 0) return texture;  // no image (e.g. an extension's only): drawn untextured
  if (source.source >= static_cast<int>(model_.images.size()))
    fail(where + ".source", "image index " + std::to_string(source.source) + " is out of range");
  tinygltf::Image& image = model_.images[source.source];
  const std::string imageWhere = indexed("images", source.source);
  if (imageTexture_.empty()) imageTexture_.assign(model_.images.size(), -1);
  if (const int earlier = imageTexture_[source.source]; earlier >= 0) {  // the image is converted already
    const Texture& first = built[static_cast<std::size_t>(earlier)];
    charge(imageBytes_, limits_.imageBytes, first.rgba.size(), "image-bytes", where,
           "its RGBA copy of " + imageWhere + " (" + std::to_string(first.rgba.size()) + " bytes)");
    texture.width = first.width;
    texture.height = first.height;
    texture.rgba = first.rgba;
    return texture;
  }
  const int channels = image.component;
  const int bytesPerChannel = image.bits == 16 ? 2 : 1;
  if (image.width <= 0 || image.height <= 0 || channels < 1 || channels > 4 || (image.bits != 8 && image.bits != 16))
    fail(imageWhere, "could not be decoded");
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.image.size() < pixels * static_cast<std::size_t>(channels * bytesPerChannel))
    fail(imageWhere, "decoded data is shorter than its size");
  const auto rgbaBytes = static_cast<std::uint64_t>(pixels) * 4;
  texture.width = image.width;
  texture.height = image.height;
  if (channels == 4 && bytesPerChannel == 1 && image.image.size() == rgbaBytes) {
    imageTexture_[source.source] = index;
    texture.rgba = std::move(image.image);  // already RGBA8: no copy
    return texture;
  }
  charge(imageBytes_, limits_.imageBytes, rgbaBytes, "image-bytes", where,
         "its RGBA copy of " + imageWhere + " (" + std::to_string(rgbaBytes) + " bytes)");
  imageTexture_[source.source] = index;
  texture.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    std::uint8_t c[4] = {0, 0, 0, 255};
    for (int k = 0; k < channels; ++k) {
      const std::size_t at = (i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)) * bytesPerChannel;
      if (bytesPerChannel == 1) {
        c[k] = image.image[at];
      } else {  // 16-bit samples are native uint16: keep the high byte
        std::uint16_t v;
        std::memcpy(&v, &image.image[at], 2);
        c[k] = static_cast<std::uint8_t>(v >> 8);
      }
    }
    if (channels <= 2) {  // grey or grey+alpha
      c[3] = channels == 2 ? c[1] : 255;
      c[1] = c[2] = c[0];
    }
    std::memcpy(&texture.rgba[i * 4], c, 4);
  }
  return texture;
}

void SceneBuilder::computeBounds(Scene& scene) {
  for (int n : scene.drawnNodes) {
    const Node& node = scene.nodes[n];
    for (const Primitive& p : scene.meshes[node.mesh].primitives)
      for (const glm::vec3& v : p.positions) scene.bounds.extend(glm::vec3(node.world * glm::vec4(v, 1.0f)));
  }
  if (scene.bounds.empty()) {
    warn("scene", "nothing to draw: no triangles in the scene");
    scene.boundingSphere = {glm::vec3(0), 1.0f};
    return;
  }
  const glm::vec3 center = (scene.bounds.min + scene.bounds.max) * 0.5f;
  float radius = 0;
  for (int n : scene.drawnNodes) {
    const Node& node = scene.nodes[n];
    for (const Primitive& p : scene.meshes[node.mesh].primitives)
      for (const glm::vec3& v : p.positions)
        radius = std::max(radius, glm::length(glm::vec3(node.world * glm::vec4(v, 1.0f)) - center));
  }
  // A single point or a flat, zero-size model still needs a camera distance.
  scene.boundingSphere = {center, radius > 0 ? radius : 1.0f};
}

Scene SceneBuilder::build() {
  Scene scene;
  scene.stats.sceneCount = model_.scenes.size();
  scene.stats.animationCount = model_.animations.size();
  buildNodes(scene);

  if (model_.defaultScene >= static_cast<int>(model_.scenes.size()))
    fail("scene", "scene index " + std::to_string(model_.defaultScene) + " is out of range (the file has " +
                      std::to_string(model_.scenes.size()) + " scenes)");
  scene.sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : (model_.scenes.empty() ? -1 : 0);
  if (scene.sceneIndex >= 0) {
    const tinygltf::Scene& source = model_.scenes[scene.sceneIndex];
    scene.name = source.name;
    for (std::size_t i = 0; i < source.nodes.size(); ++i) {
      const int root = source.nodes[i];
      if (root < 0 || root >= static_cast<int>(scene.nodes.size()))
        fail(indexed("scenes", scene.sceneIndex) + ".nodes[" + std::to_string(i) + "]",
             "node index " + std::to_string(root) + " is out of range");
      scene.roots.push_back(root);
    }
  } else {
    // No scene at all: draw every node that is nobody's child.
    std::vector<bool> isChild(scene.nodes.size(), false);
    for (const Node& node : scene.nodes)
      for (int child : node.children) isChild[child] = true;
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
      if (!isChild[i]) scene.roots.push_back(static_cast<int>(i));
  }
  traverse(scene);
  chargeDrawing(scene);

  // Only meshes the drawn scene uses are read; the others keep their slot, empty.
  scene.meshes.resize(model_.meshes.size());
  std::vector<bool> built(model_.meshes.size(), false);
  for (int n : scene.drawnNodes) {
    const int m = scene.nodes[n].mesh;
    if (!built[m]) scene.meshes[m] = buildMesh(m, scene.stats);
    built[m] = true;
  }
  for (int i = 0; i < static_cast<int>(model_.materials.size()); ++i) scene.materials.push_back(buildMaterial(i));
  for (int i = 0; i < static_cast<int>(model_.textures.size()); ++i)
    scene.textures.push_back(buildTexture(i, scene.textures));
  computeBounds(scene);
  return scene;
}

// --- Checks of what tinygltf would otherwise trip over -----------------------------------------

// Rejects JSON nested deeper than kMaxJsonDepth before tinygltf recurses into it. `where` names the
// first levels of the deep member (e.g. "meshes[0].extras"); the scan only tracks strings and
// brackets, which is enough on valid JSON, and on invalid JSON tinygltf reports the syntax error.
void checkJsonDepth(const std::string& path, const std::string& text, const char* what) {
  struct Level {
    bool array = false;
    std::size_t index = 0;
    std::string key;
  };
  std::vector<Level> levels;
  std::string lastString;
  bool inString = false, escaped = false;
  for (std::size_t at = 0; at < text.size(); ++at) {
    const char c = text[at];
    if (inString) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        inString = false;
      else if (levels.size() <= 4 && lastString.size() < 64)
        lastString += c;
      continue;
    }
    switch (c) {
      case '"':
        inString = true;
        lastString.clear();
        break;
      case ':':
        if (!levels.empty()) levels.back().key = lastString;
        break;
      case ',':
        if (!levels.empty() && levels.back().array) ++levels.back().index;
        break;
      case ']':
      case '}':
        if (!levels.empty()) levels.pop_back();
        break;
      case '[':
      case '{': {
        if (static_cast<int>(levels.size()) == kMaxJsonDepth) {
          std::string where;
          for (std::size_t i = 0; i < levels.size() && i < 4; ++i) {
            const Level& level = levels[i];
            if (level.array)
              where += "[" + std::to_string(level.index) + "]";
            else if (!level.key.empty())
              where += (where.empty() ? "" : ".") + level.key;
          }
          throw InputError(path, where,
                           "JSON nested more than " + std::to_string(kMaxJsonDepth) + " levels deep (at byte " +
                               std::to_string(at) + " of " + what + ")");
        }
        Level level;
        level.array = c == '[';
        levels.push_back(level);
        break;
      }
      default: break;
    }
  }
}

// What the callbacks below need and found wrong, so an error can name the place instead of tinygltf's text.
struct LoadContext {
  const tinygltf::Model* model = nullptr;
  const LoadLimits* limits = nullptr;
  std::map<std::string, Bytes>* resources = nullptr;  // what the pre-pass read, by the name tinygltf asks for
  std::uint64_t decodedImageBytes = 0;
  std::string where, reason;  // the first image failure

  bool fail(const std::string& at, const std::string& why, std::string* err) {
    if (where.empty() && reason.empty()) {
      where = at;
      reason = why;
    }
    if (err) *err += at + ": " + why + "\n";
    return false;
  }
};

// tinygltf's file callbacks: it never touches the file system. Every URI was resolved, contained and
// read by the pre-pass, and renamed in the JSON to a key of LoadContext::resources.
bool resourceExists(const std::string& name, void* user) {
  return static_cast<LoadContext*>(user)->resources->count(name) > 0;
}
std::string resourceName(const std::string& name, void*) { return name; }
bool readResource(std::vector<unsigned char>* out, std::string* err, const std::string& name, void* user) {
  auto& resources = *static_cast<LoadContext*>(user)->resources;
  const auto it = resources.find(name);
  if (it == resources.end()) {
    if (err) *err += "not read by the pre-pass: " + name;
    return false;
  }
  out->swap(it->second);
  resources.erase(it);
  return true;
}
bool writeNothing(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }
// stb_image's PNG decoder grows its buffer to the length an IDAT chunk declares before it reads the
// chunk, so 40 bytes of PNG can ask for 2 GiB. Returns why the chunks do not fit in the data, or "".
std::string pngChunkProblem(const unsigned char* bytes, std::size_t size) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return "";
  std::size_t offset = 8;
  while (size - offset >= 8) {
    const std::uint32_t length = static_cast<std::uint32_t>(bytes[offset]) << 24 |
                                 static_cast<std::uint32_t>(bytes[offset + 1]) << 16 |
                                 static_cast<std::uint32_t>(bytes[offset + 2]) << 8 | bytes[offset + 3];
    std::string type;
    for (std::size_t i = 4; i < 8; ++i) {
      const char c = static_cast<char>(bytes[offset + i]);
      type += std::isalpha(static_cast<unsigned char>(c)) ? c : '?';
    }
    const std::size_t left = size - offset - 8;
    if (length > left)
      return "PNG chunk " + type + " at byte " + std::to_string(offset) + " declares " + std::to_string(length) +
             " bytes but only " + std::to_string(left) + " follow";
    if (type == "IEND") break;
    offset += 8 + std::size_t{length} + std::min<std::size_t>(4, left - length);  // + CRC
  }
  return "";
}

// tinygltf's image loader (stb_image) behind checks: an image in a bufferView must lie inside its
// buffer (tinygltf does not check), and the image's header must be readable and its size within
// kMaxImageSide and --limit image-bytes before anything is decoded; a PNG's chunks must fit in it.
bool loadImageChecked(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int width,
                      int height, const unsigned char* bytes, int size, void* user) {
  LoadContext& context = *static_cast<LoadContext*>(user);
  const std::string where = indexed("images", index);
  if (image->bufferView >= 0) {
    // tinygltf has checked both indices before calling.
    const tinygltf::BufferView& view = context.model->bufferViews[static_cast<std::size_t>(image->bufferView)];
    const std::size_t bufferSize = context.model->buffers[static_cast<std::size_t>(view.buffer)].data.size();
    const std::string viewName = indexed("bufferViews", image->bufferView);
    if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
      return context.fail(where,
                          viewName + " (bytes " + std::to_string(view.byteOffset) + " + " +
                              std::to_string(view.byteLength) + ") runs past the end of " +
                              indexed("buffers", view.buffer) + " (" + std::to_string(bufferSize) + " bytes)",
                          err);
    if (view.byteLength > static_cast<std::size_t>(INT_MAX))
      return context.fail(where, viewName + " is larger than 2 GiB", err);
  }
  if (size <= 0 || bytes == nullptr) return context.fail(where, "has no image data", err);
  if (const std::string problem = pngChunkProblem(bytes, static_cast<std::size_t>(size)); !problem.empty())
    return context.fail(where, problem, err);
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(bytes, size, &w, &h, &channels)) {
    const char* why = stbi_failure_reason();
    return context.fail(where,
                        std::string("is not an image quatview can decode (PNG, JPEG, BMP, GIF, ...): ") +
                            (why ? why : "unknown format"),
                        err);
  }
  if (w > kMaxImageSide || h > kMaxImageSide)
    return context.fail(where,
                        std::to_string(w) + "x" + std::to_string(h) + " pixels is larger than the limit of " +
                            std::to_string(kMaxImageSide) + " pixels a side",
                        err);
  const int bytesPerChannel = stbi_is_hdr_from_memory(bytes, size)      ? 4
                              : stbi_is_16_bit_from_memory(bytes, size) ? 2
                                                                        : 1;
  const std::uint64_t decoded = std::uint64_t(w) * std::uint64_t(h) * 4u * std::uint64_t(bytesPerChannel);
  const std::uint64_t limit = context.limits->imageBytes;
  if (decoded > limit || context.decodedImageBytes > limit - decoded)
    return context.fail(where,
                        "decoding it (" + std::to_string(w) + "x" + std::to_string(h) +
                            ") would take the file's images to " + std::to_string(context.decodedImageBytes + decoded) +
                            " bytes, more than the limit of " + std::to_string(limit) +
                            " (--limit image-bytes=N raises it)",
                        err);
  context.decodedImageBytes += decoded;
  if (bytesPerChannel == 1 && size >= 8 && png_sig_cmp(bytes, 0, 8) == 0) {
    int decodedWidth = 0, decodedHeight = 0;
    const std::string problem =
        decodePngRgba8(bytes, static_cast<std::size_t>(size), decodedWidth, decodedHeight, image->image);
    if (!problem.empty()) return context.fail(where, "could not be decoded: " + problem, err);
    image->width = decodedWidth;
    image->height = decodedHeight;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    return true;
  }
  std::string decodeError;  // no user data: tinygltf's default options (RGBA)
  if (tinygltf::LoadImageData(image, index, &decodeError, warn, width, height, bytes, size, nullptr)) return true;
  return context.fail(where, "could not be decoded: " + oneLine(decodeError), err);
}

// --- The load: pre-pass, then tinygltf, then the conversion ----------------------------------------

// Bytes of JSON under every "extras" (quatview never uses them; tinygltf would keep them at about 100
// times their size), found before they are stripped.
std::uint64_t extrasBytes(const nlohmann::json& value, std::string& firstPointer, const std::string& pointer,
                          std::uint64_t limit, std::uint64_t& total) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      const std::string p = pointer + "/" + it.key();
      if (it.key() == "extras") {
        total += it->dump().size();
        if (total > limit && firstPointer.empty()) firstPointer = p;
      } else {
        extrasBytes(*it, firstPointer, p, limit, total);
      }
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      extrasBytes(value[i], firstPointer, pointer + "/" + std::to_string(i), limit, total);
  }
  return total;
}

// The document as tinygltf 2.7 can read it: what quatview ignores is removed and what 2.7 is stricter
// about than the specification is worked around (docs/CLI.md, "What quatview reads"):
// - "extras" everywhere are dropped (never used; tinygltf keeps them at ~100x their size);
// - integers written as 2.0 become 2 (tinygltf treats a float where it wants an integer as missing);
// - animation channels without a node (KHR_animation_pointer, or ignored per the spec) are dropped;
// - a buffer without uri that no bufferView reads gets one byte (2.7 refuses a buffer without data);
// - every buffer or image the pre-pass read is renamed to a key of `resources`.
void prepareForTinygltf(nlohmann::json& value) {
  if (value.is_object()) {
    value.erase("extras");
    for (auto& member : value) prepareForTinygltf(member);
  } else if (value.is_array()) {
    for (auto& element : value) prepareForTinygltf(element);
  } else if (value.is_number_float()) {
    const double d = value.get<double>();
    if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9007199254740992.0)
      value = static_cast<std::int64_t>(d);
  }
}

// Whether an issue stops a load: what changes the picture, and with --strict every warning too.
bool blocks(const Issue& issue, bool strict) { return issue.refuses || (strict && issue.severity != Severity::Info); }

class Loader {
 public:
  // collectAll: go on to the data checks after a structural error too (validate reports everything).
  Loader(const std::string& path, const LoadOptions& options, bool collectAll)
      : path_(path), options_(options), collectAll_(collectAll) {}

  // Runs every step while nothing refuses the file; problems go to issues(). Throws InputError when
  // the file cannot be read at all.
  std::optional<LoadedScene> run();
  std::vector<Issue>& issues() { return issues_; }

 private:
  std::optional<LoadedScene> runSteps();
  bool refused() const {
    for (const Issue& i : issues_)
      if (blocks(i, options_.strict)) return true;
    return false;
  }
  void refuse(const std::string& code, const std::string& pointer, const std::string& message) {
    issues_.push_back({Severity::Error, code, pointer, message, true});
  }
  // Reads the bytes every buffer and image URI names (data: URIs decoded), or refuses the URI.
  void readResources();
  std::optional<Bytes> readUri(const std::string& uri, const std::string& pointer);

  const std::string& path_;
  const LoadOptions& options_;
  const bool collectAll_;
  std::vector<Issue> issues_;
  ModelFile file_;
  nlohmann::json root_;
  std::vector<std::optional<Bytes>> buffers_, images_;
  std::uint64_t resourceBytes_ = 0;
};

std::optional<Bytes> Loader::readUri(const std::string& uri, const std::string& pointer) {
  const std::string shown = "\"" + shortened(uri) + "\"";
  if (uri.compare(0, 5, "data:") == 0) {
    std::string mime, reason;
    auto bytes = decodeDataUri(uri, mime, reason);
    if (!bytes) refuse("INVALID_URI", pointer, "the data URI " + reason);
    return bytes;
  }
  const ResolvedUri resolved = resolveUri(path_, uri, options_.resourceDirs);
  if (resolved.file.empty()) {
    refuse("QUATVIEW_URI_NOT_READ", pointer, shown + " " + resolved.reason);
    return std::nullopt;
  }
  const std::uint64_t limit = options_.limits.fileBytes;
  try {
    std::string bytes = readRegularFile(resolved.file, limit - std::min(limit, resourceBytes_), "--limit file-bytes");
    resourceBytes_ += bytes.size();
    return Bytes(bytes.begin(), bytes.end());
  } catch (const InputError& e) {
    // The reason only: the resolved path is inside the allowed folders, but the URI is what the file says.
    refuse("IO_ERROR", pointer, "cannot read " + shown + ": " + e.reason());
    return std::nullopt;
  }
}

void Loader::readResources() {
  for (const char* array : {"buffers", "images"}) {
    const bool buffers = std::string(array) == "buffers";
    auto& out = buffers ? buffers_ : images_;
    const auto items = root_.find(array);
    if (items == root_.end() || !items->is_array()) continue;
    out.resize(items->size());
    for (std::size_t i = 0; i < items->size(); ++i) {
      const nlohmann::json& item = (*items)[i];
      const std::string pointer = "/" + std::string(array) + "/" + std::to_string(i);
      const auto uri = item.find("uri");
      if (uri != item.end() && uri->is_string())
        out[i] = readUri(uri->get<std::string>(), pointer + "/uri");
      else if (buffers && i == 0 && file_.bin)  // a GLB's first buffer is its BIN chunk
        out[i] = std::move(*file_.bin);
    }
  }
}

std::optional<LoadedScene> Loader::run() {
  try {
    return runSteps();
  } catch (const nlohmann::json::exception& e) {
    // The checks read the document defensively; should one still meet a value of an unexpected type,
    // the file is refused like any other bad input, never as a failure of quatview.
    refuse("QUATVIEW_JSON", "", "unexpected JSON: " + shortened(e.what(), 200));
    return std::nullopt;
  }
}

std::optional<LoadedScene> Loader::runSteps() {
  file_ = readModelFile(path_, options_.limits);
  issues_ = file_.issues;
  if (refused()) return std::nullopt;  // a broken GLB container
  checkJsonDepth(path_, file_.json, file_.binary ? "the JSON chunk" : "the file");
  try {
    root_ = nlohmann::json::parse(file_.json);
  } catch (const nlohmann::json::exception& e) {  // a syntax error, or a number past double's range
    std::string what = e.what();
    if (const auto bracket = what.find("] "); what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    refuse("INVALID_JSON", "", "invalid JSON: " + shortened(what, 200));
    return std::nullopt;
  }
  std::string().swap(file_.json);
  if (!root_.is_object()) {
    refuse("INVALID_JSON", "", "the JSON is not an object");
    return std::nullopt;
  }
  std::string extrasPointer;
  std::uint64_t extrasTotal = 0;
  extrasBytes(root_, extrasPointer, "", options_.limits.extrasBytes, extrasTotal);
  if (!extrasPointer.empty())
    refuse("QUATVIEW_EXTRAS_TOO_LARGE", extrasPointer,
           "the file's \"extras\" reach " + std::to_string(extrasTotal) + " bytes, more than the limit of " +
               std::to_string(options_.limits.extrasBytes) + " (--limit extras-bytes=N)");
  checkDocument(root_, file_.binary, file_.bin.has_value(), issues_);
  if (refused() && !collectAll_) return std::nullopt;
  readResources();
  checkData(root_, buffers_, images_, issues_);
  if (refused()) return std::nullopt;

  // Hand tinygltf the document with every resource renamed to a key of `resources`.
  std::map<std::string, Bytes> resources;
  prepareForTinygltf(root_);
  if (auto buffers = root_.find("buffers"); buffers != root_.end()) {
    std::vector<bool> read(buffers->size(), false);
    if (auto views = root_.find("bufferViews"); views != root_.end())
      for (const auto& view : *views) read[view["buffer"].get<std::size_t>()] = true;
    for (std::size_t i = 0; i < buffers->size(); ++i) {
      nlohmann::json& buffer = (*buffers)[i];
      const std::string key = "quatview-buffer-" + std::to_string(i);
      Bytes bytes = i < buffers_.size() && buffers_[i] ? std::move(*buffers_[i]) : Bytes();
      if (bytes.empty() && !read[i]) bytes.assign(1, 0), buffer["byteLength"] = 1;
      if (bytes.empty()) {
        refuse("BUFFER_MISSING_GLB_DATA", "/buffers/" + std::to_string(i), "the buffer has no data (no uri)");
        return std::nullopt;
      }
      bytes.resize(buffer["byteLength"].get<std::size_t>());  // a GLB chunk's padding, a longer file
      resources[key] = std::move(bytes);
      buffer["uri"] = key;
    }
  }
  if (auto images = root_.find("images"); images != root_.end())
    for (std::size_t i = 0; i < images->size(); ++i)
      if (i < images_.size() && images_[i]) {
        const std::string key = "quatview-image-" + std::to_string(i);
        resources[key] = std::move(*images_[i]);
        (*images)[i]["uri"] = key;
      }
  if (auto animations = root_.find("animations"); animations != root_.end())
    for (auto& animation : *animations) {
      auto& channels = animation["channels"];
      nlohmann::json kept = nlohmann::json::array();
      for (auto& channel : channels)
        if (channel["target"].contains("node") && channel["target"]["path"] != "pointer") kept.push_back(channel);
      channels = std::move(kept);
    }
  const std::string json = root_.dump();
  root_ = nlohmann::json();

  tinygltf::Model model;
  LoadContext context;
  context.model = &model;
  context.limits = &options_.limits;
  context.resources = &resources;
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(&loadImageChecked, &context);
  gltf.SetFsCallbacks({&resourceExists, &resourceName, &readResource, &writeNothing, &context});
  std::string error, warning;
  // tinygltf's own complaints about what the pre-pass accepted (a skin without inverseBindMatrices)
  // are not failures: only its result is.
  const bool ok =
      gltf.LoadASCIIFromString(&model, &error, &warning, json.c_str(), static_cast<unsigned int>(json.size()), "");
  if (!context.reason.empty()) {
    refuse("IMAGE_DATA_INVALID", pointerFromDotted(context.where), context.reason);
    return std::nullopt;
  }
  if (!ok) {
    refuse("QUATVIEW_TINYGLTF", "", "tinygltf could not read it: " + shortened(oneLine(error), 200));
    return std::nullopt;
  }
  LoadedScene loaded;
  for (const Issue& i : issues_)
    loaded.warnings.push_back((i.pointer.empty() ? "" : dottedPointer(i.pointer) + ": ") + i.message);
  try {
    loaded.scene = SceneBuilder(path_, model, options_.limits, context.decodedImageBytes, loaded.warnings).build();
  } catch (const InputError& e) {
    refuse("QUATVIEW_LOAD_ERROR", pointerFromDotted(e.where()), e.reason());
    return std::nullopt;
  }
  return loaded;
}

}  // namespace

LoadedScene loadGltf(const std::string& path, const LoadOptions& options) {
  Loader loader(path, options, false);
  std::optional<LoadedScene> loaded = loader.run();
  for (const Issue& i : loader.issues())
    if (blocks(i, options.strict))
      throw InputError(path, dottedPointer(i.pointer),
                       i.message + (i.refuses ? "" : " (--strict refuses " + i.code + ")"));
  if (!loaded) throw InputError(path, "", "could not be loaded");
  return std::move(*loaded);
}

ValidationReport validateGltf(const std::string& path, const LoadOptions& options) {
  Loader loader(path, options, true);
  loader.run();
  ValidationReport report;
  report.issues = std::move(loader.issues());
  return report;
}

}  // namespace quatview
