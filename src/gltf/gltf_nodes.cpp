// The asset's structure: nodes and their rest transforms, the drawn scene's traversal, instancing,
// skins, cameras and lights.
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/rotation.h"
#include "gltf/gltf_builder.h"
#include "scene/geometry.h"

namespace quatview {
namespace {

bool allFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// "3" -> 3; "" and names -> -1.
int parseIndex(const std::string& text) {
  if (text.empty() || text.size() > 9 || !std::all_of(text.begin(), text.end(), ::isdigit)) return -1;
  return std::stoi(text);
}

constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";

// The node's EXT_mesh_gpu_instancing attributes object; nullptr without one (the pre-pass checked its
// shape and accessors).
const tinygltf::Value* instancingAttributes(const tinygltf::Node& node) {
  const auto it = node.extensions.find(kInstancing);
  if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes")) return nullptr;
  const tinygltf::Value& attributes = it->second.Get("attributes");
  return attributes.IsObject() && !attributes.Keys().empty() ? &attributes : nullptr;
}

std::uint64_t instanceCount(const BuildContext& ctx, int node) {
  const tinygltf::Value* attributes = instancingAttributes(ctx.model.nodes[static_cast<std::size_t>(node)]);
  if (!attributes) return 1;
  const tinygltf::Value& first = attributes->Get(attributes->Keys().front());
  const std::string where = indexed("nodes", node) + ".extensions." + kInstancing + ".attributes";
  if (!first.IsInt()) fail(ctx, where, "an attribute is not an accessor index");
  return ctx.accessors.accessorAt(first.GetNumberAsInt(), where).count;
}

Transform restTransform(const BuildContext& ctx, const tinygltf::Node& node, int index) {
  const std::string where = indexed("nodes", index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !allFinite(node.matrix)) fail(ctx, where + ".matrix", "must be 16 finite numbers");
    return glm::mat4(glm::make_mat4(node.matrix.data()));  // glTF and GLM are both column-major
  }
  TRS t;
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !allFinite(node.translation))
      fail(ctx, where + ".translation", "must be 3 finite numbers");
    t.translation = glm::vec3(glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !allFinite(node.rotation))
      fail(ctx, where + ".rotation", "must be 4 finite numbers");
    const auto unit = normalizedRotation(quatFromGltf(node.rotation.data()));
    if (!unit) fail(ctx, where + ".rotation", "is a zero quaternion");
    t.rotation = *unit;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) fail(ctx, where + ".scale", "must be 3 finite numbers");
    t.scale = glm::vec3(glm::make_vec3(node.scale.data()));
  }
  return t;
}

}  // namespace

void buildInstances(const BuildContext& ctx, Scene& scene) {
  for (int n : scene.drawnNodes) {
    const tinygltf::Value* attributes = instancingAttributes(ctx.model.nodes[static_cast<std::size_t>(n)]);
    if (!attributes) continue;
    const std::string where = indexed("nodes", n) + ".extensions." + kInstancing + ".attributes";
    const auto count = static_cast<std::size_t>(instanceCount(ctx, n));
    const std::vector<int> floats{TINYGLTF_COMPONENT_TYPE_FLOAT};
    const auto read = [&](const std::string& name, int type, const std::vector<int>& componentTypes) {
      const std::string at = where + "." + name;
      const tinygltf::Value& index = attributes->Get(name);
      if (!index.IsInt()) fail(ctx, at, "is not an accessor index");
      std::vector<float> values = ctx.accessors.readFloats(index.GetNumberAsInt(), {type}, componentTypes, true, at);
      for (float v : values)
        if (!std::isfinite(v)) fail(ctx, at, "a value is not finite");
      return values;
    };
    Node& node = scene.nodes[static_cast<std::size_t>(n)];
    node.instances.assign(count, TRS());
    for (const std::string& name : attributes->Keys()) {
      if (name == "TRANSLATION") {
        const std::vector<float> t = read(name, TINYGLTF_TYPE_VEC3, floats);
        for (std::size_t i = 0; i < count; ++i) node.instances[i].translation = glm::make_vec3(&t[3 * i]);
      } else if (name == "ROTATION") {
        const std::vector<float> r =
            read(name, TINYGLTF_TYPE_VEC4,
                 {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_SHORT});
        for (std::size_t i = 0; i < count; ++i) {
          // Through the node rotation's own path, so an instance equals a node with the same numbers.
          const double xyzw[4] = {r[4 * i], r[4 * i + 1], r[4 * i + 2], r[4 * i + 3]};
          const auto unit = normalizedRotation(quatFromGltf(xyzw));
          if (!unit) fail(ctx, where + ".ROTATION", "instance " + std::to_string(i) + " is a zero quaternion");
          node.instances[i].rotation = *unit;
        }
      } else if (name == "SCALE") {
        const std::vector<float> s = read(name, TINYGLTF_TYPE_VEC3, floats);
        for (std::size_t i = 0; i < count; ++i) node.instances[i].scale = glm::make_vec3(&s[3 * i]);
      } else if (name.rfind('_', 0) == 0) {
        const tinygltf::Value& index = attributes->Get(name);
        const tinygltf::Accessor& accessor = ctx.accessors.accessorAt(index.GetNumberAsInt(), where + "." + name);
        InstanceAttribute custom;
        custom.name = name;
        custom.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        custom.values =
            ctx.accessors.readFloats(index.GetNumberAsInt(),
                                     {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC2, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4,
                                      TINYGLTF_TYPE_MAT2, TINYGLTF_TYPE_MAT3, TINYGLTF_TYPE_MAT4},
                                     {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                      TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_COMPONENT_TYPE_FLOAT},
                                     false, where + "." + name);
        node.instanceAttributes.push_back(std::move(custom));
      }
    }
  }
}

void chargeDrawing(BuildContext& ctx, const Scene& scene) {
  for (int n : scene.drawnNodes) {
    const tinygltf::Mesh& mesh = ctx.model.meshes[static_cast<std::size_t>(scene.nodes[n].mesh)];
    const bool instanced = instancingAttributes(ctx.model.nodes[static_cast<std::size_t>(n)]) != nullptr;
    const std::uint64_t copies = instanceCount(ctx, n);
    // amount x copies, saturated past the limit (a hostile count cannot wrap round).
    const auto times = [&](std::uint64_t amount, std::uint64_t limit) {
      return copies > 0 && amount > limit / copies ? limit + 1 : amount * copies;
    };
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const tinygltf::Primitive& primitive = mesh.primitives[p];
      const std::string where = indexed("meshes", scene.nodes[n].mesh) + ".primitives[" + std::to_string(p) + "]";
      const int mode = primitive.mode < 0 ? kTriangles : primitive.mode;
      if (mode < 0 || mode > kTriangleFan) continue;
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) continue;
      const int indices = primitive.indices;
      const int counted = indices >= 0 ? indices : position->second;
      if (counted < 0 || static_cast<std::size_t>(counted) >= ctx.model.accessors.size()) continue;
      const std::uint64_t each = mode < kTriangles ? 0 : triangleCount(mode, ctx.model.accessors[counted].count);
      if (!instanced) {
        const std::string by = " (drawn by " + indexed("nodes", n) + ")";
        charge(ctx, Budget::DrawCalls, 1, where, "drawing it" + by);
        charge(ctx, Budget::Triangles, each, where, "its " + std::to_string(each) + " triangles" + by);
        continue;
      }
      // Every instance counts as a node drawing the primitive would: its triangles, its vertices and a
      // draw (the frame holds per-instance matrices), the triangles first (the largest multiple).
      const std::string by = " (drawn by " + indexed("nodes", n) + ", " + std::to_string(copies) + " instances)";
      charge(ctx, Budget::Triangles, times(each, ctx.options.limits.triangles), where,
             "its " + std::to_string(each) + " x " + std::to_string(copies) + " triangles" + by);
      if (position->second >= 0 && static_cast<std::size_t>(position->second) < ctx.model.accessors.size()) {
        const std::uint64_t vertices = ctx.model.accessors[static_cast<std::size_t>(position->second)].count;
        charge(ctx, Budget::Vertices, times(vertices, ctx.options.limits.vertices), where,
               "its " + std::to_string(vertices) + " x " + std::to_string(copies) + " instanced vertices" + by);
      }
      charge(ctx, Budget::DrawCalls, times(1, ctx.options.limits.drawCalls), where, "drawing it" + by);
    }
  }
}

// Depth-first from the roots without recursion (a hostile file can nest deeply). The pre-pass refuses
// cycles and nodes with two parents (NODE_LOOP, NODE_PARENT_OVERRIDE); the walk still stops at one, as
// it would not end otherwise.
void traverse(const BuildContext& ctx, Scene& scene) {
  enum class State { Unvisited, OnPath, Done };
  std::vector<State> state(scene.nodes.size(), State::Unvisited);
  struct Frame {
    int node;
    std::size_t nextChild;
  };
  const auto visit = [&](int n) {
    state[static_cast<std::size_t>(n)] = State::OnPath;
    scene.traversal.push_back(n);
    if (scene.nodes[static_cast<std::size_t>(n)].mesh >= 0) scene.drawnNodes.push_back(n);
  };
  for (int root : scene.roots) {
    if (state[static_cast<std::size_t>(root)] != State::Unvisited)
      fail(ctx, indexed("scenes", scene.sceneIndex) + ".nodes", "node " + std::to_string(root) + " is listed twice");
    std::vector<Frame> stack{{root, 0}};
    visit(root);
    while (!stack.empty()) {
      Frame& frame = stack.back();
      const Node& node = scene.nodes[static_cast<std::size_t>(frame.node)];
      if (frame.nextChild == node.children.size()) {
        state[static_cast<std::size_t>(frame.node)] = State::Done;
        stack.pop_back();
        continue;
      }
      const int child = node.children[frame.nextChild++];
      const std::string where = indexed("nodes", frame.node) + ".children";
      if (state[static_cast<std::size_t>(child)] == State::OnPath)
        fail(ctx, where, "node " + std::to_string(child) + " is its own ancestor (a cycle)");
      if (state[static_cast<std::size_t>(child)] == State::Done ||
          scene.nodes[static_cast<std::size_t>(child)].parent != frame.node)
        fail(ctx, where, "node " + std::to_string(child) + " has more than one parent");
      visit(child);
      stack.push_back({child, 0});
    }
  }
}

void buildNodes(const BuildContext& ctx, Scene& scene) {
  const int count = static_cast<int>(ctx.model.nodes.size());
  scene.nodes.resize(ctx.model.nodes.size());
  const auto reference = [&](int value, std::size_t size, const std::string& where, const char* what) {
    if (value < -1 || value >= static_cast<int>(size))
      fail(ctx, where,
           std::string(what) + " index " + std::to_string(value) + " is out of range (the file has " +
               std::to_string(size) + ")");
    return value;
  };
  for (int i = 0; i < count; ++i) {
    const tinygltf::Node& source = ctx.model.nodes[static_cast<std::size_t>(i)];
    const std::string where = indexed("nodes", i);
    Node& node = scene.nodes[static_cast<std::size_t>(i)];
    node.name = source.name;
    node.rest = restTransform(ctx, source, i);
    node.mesh = reference(source.mesh, ctx.model.meshes.size(), where + ".mesh", "mesh");
    node.skin = reference(source.skin, ctx.model.skins.size(), where + ".skin", "skin");
    node.camera = reference(source.camera, ctx.model.cameras.size(), where + ".camera", "camera");
    // One that is not an object is drawn without (the pre-pass reports TYPE_MISMATCH).
    if (const auto it = source.extensions.find("KHR_lights_punctual");
        it != source.extensions.end() && it->second.IsObject()) {
      const tinygltf::Value& light = it->second.Get("light");
      const std::string at = where + ".extensions.KHR_lights_punctual.light";
      if (!light.IsNumber() || light.GetNumberAsDouble() != std::floor(light.GetNumberAsDouble()))
        fail(ctx, at, "must be a light index");
      node.light = reference(static_cast<int>(std::clamp(light.GetNumberAsDouble(), -2.0, 1e9)),
                             ctx.model.lights.size(), at, "light");
    }
    for (double w : source.weights) {
      if (!std::isfinite(w)) fail(ctx, where + ".weights", "must be finite numbers");
      node.weights.push_back(static_cast<float>(w));
    }
    for (std::size_t c = 0; c < source.children.size(); ++c) {
      const int child = source.children[c];
      if (child < 0 || child >= count)
        fail(ctx, where + ".children[" + std::to_string(c) + "]",
             "node index " + std::to_string(child) + " is out of range (the file has " + std::to_string(count) +
                 " nodes)");
      node.children.push_back(child);
    }
  }
  for (int i = 0; i < count; ++i)
    for (int child : scene.nodes[static_cast<std::size_t>(i)].children) {
      Node& c = scene.nodes[static_cast<std::size_t>(child)];
      if (c.parent < 0) c.parent = i;  // a second parent is refused when the traversal meets it
    }
}

int chooseScene(const BuildContext& ctx) {
  const std::string& wanted = ctx.options.scene;
  const int count = static_cast<int>(ctx.model.scenes.size());
  if (ctx.model.defaultScene >= count)
    fail(ctx, "scene",
         "scene index " + std::to_string(ctx.model.defaultScene) + " is out of range (the file has " +
             std::to_string(count) + " scenes)");
  if (wanted.empty()) return ctx.model.defaultScene >= 0 ? ctx.model.defaultScene : (count == 0 ? -1 : 0);
  if (const int index = parseIndex(wanted); index >= 0 && index < count) return index;
  for (int i = 0; i < count; ++i)
    if (ctx.model.scenes[static_cast<std::size_t>(i)].name == wanted) return i;
  std::string choices;
  for (int i = 0; i < count; ++i) {
    const std::string& name = ctx.model.scenes[static_cast<std::size_t>(i)].name;
    choices += (i ? ", " : "") + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
  }
  throw InputError(
      ctx.path, "--scene",
      "no scene " + wanted + " in the file; it has " + (count ? std::to_string(count) + ": " + choices : "none"));
}

void buildSkins(const BuildContext& ctx, Scene& scene) {
  for (int s = 0; s < static_cast<int>(ctx.model.skins.size()); ++s) {
    const tinygltf::Skin& source = ctx.model.skins[static_cast<std::size_t>(s)];
    const std::string where = indexed("skins", s);
    Skin skin;
    skin.name = source.name;
    skin.joints = source.joints;  // node indices the pre-pass checked (UNRESOLVED_REFERENCE)
    skin.skeleton = source.skeleton;
    skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
    if (source.inverseBindMatrices >= 0) {
      const std::string at = where + ".inverseBindMatrices";
      const std::vector<float> m = ctx.accessors.readFloats(source.inverseBindMatrices, {TINYGLTF_TYPE_MAT4},
                                                            {TINYGLTF_COMPONENT_TYPE_FLOAT}, false, at);
      if (m.size() / 16 < skin.joints.size())
        fail(
            ctx, at,
            "has " + std::to_string(m.size() / 16) + " matrices for " + std::to_string(skin.joints.size()) + " joints");
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        for (std::size_t k = 0; k < 16; ++k)
          if (!std::isfinite(m[16 * j + k])) fail(ctx, at, "matrix " + std::to_string(j) + " is not finite");
        skin.inverseBindMatrices[j] = glm::make_mat4(&m[16 * j]);
      }
    }
    scene.skins.push_back(std::move(skin));
  }
}

void buildCameras(const BuildContext& ctx, Scene& scene) {
  for (int c = 0; c < static_cast<int>(ctx.model.cameras.size()); ++c) {
    const tinygltf::Camera& source = ctx.model.cameras[static_cast<std::size_t>(c)];
    const std::string where = indexed("cameras", c);
    SceneCamera camera;
    camera.name = source.name;
    // The pre-pass refused a type other than these two and every value out of its range; the float
    // projection still needs zfar beyond znear once they are floats.
    if (source.type == "orthographic") {
      const auto& o = source.orthographic;
      camera.projection = Projection::Orthographic;
      camera.xmag = static_cast<float>(o.xmag);
      camera.ymag = static_cast<float>(o.ymag);
      camera.znear = static_cast<float>(o.znear);
      camera.zfar = static_cast<float>(o.zfar);
      if (camera.zfar <= camera.znear) fail(ctx, where + ".orthographic.zfar", "must be greater than znear");
    } else {
      const auto& p = source.perspective;
      camera.yfov = static_cast<float>(p.yfov);
      camera.aspectRatio = static_cast<float>(p.aspectRatio);  // 0 when absent
      camera.znear = static_cast<float>(p.znear);
      camera.zfar = static_cast<float>(p.zfar);  // 0 when absent: infinite
      if (camera.zfar > 0 && camera.zfar <= camera.znear)
        fail(ctx, where + ".perspective.zfar", "must be greater than znear");
    }
    scene.cameras.push_back(std::move(camera));
  }
}

void buildLights(const BuildContext& ctx, Scene& scene) {
  for (int l = 0; l < static_cast<int>(ctx.model.lights.size()); ++l) {
    const tinygltf::Light& source = ctx.model.lights[static_cast<std::size_t>(l)];
    const std::string where = "extensions.KHR_lights_punctual.lights[" + std::to_string(l) + "]";
    Light light;
    light.name = source.name;
    if (source.type == "directional")
      light.type = LightType::Directional;
    else if (source.type == "point")
      light.type = LightType::Point;
    else if (source.type == "spot")
      light.type = LightType::Spot;
    else
      fail(ctx, where + ".type", "\"" + source.type + "\" is not directional, point or spot");
    if (!source.color.empty()) {
      if (source.color.size() != 3 || !allFinite(source.color)) fail(ctx, where + ".color", "must be 3 finite numbers");
      light.color = glm::vec3(glm::make_vec3(source.color.data()));
    }
    if (!std::isfinite(source.intensity) || source.intensity < 0)
      fail(ctx, where + ".intensity", "must be a number >= 0");
    light.intensity = static_cast<float>(source.intensity);
    if (!std::isfinite(source.range) || source.range < 0) fail(ctx, where + ".range", "must be a positive number");
    light.range = static_cast<float>(source.range);
    if (light.type == LightType::Spot) {
      const double inner = source.spot.innerConeAngle, outer = source.spot.outerConeAngle;
      if (!(inner >= 0 && inner < outer && outer <= 1.5707963267948966))
        fail(ctx, where + ".spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
      light.innerConeAngle = static_cast<float>(inner);
      light.outerConeAngle = static_cast<float>(outer);
    }
    scene.lights.push_back(std::move(light));
  }
}

}  // namespace quatview
