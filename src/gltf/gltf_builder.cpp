// The asset's structure: nodes and their rest transforms, the drawn scene's traversal, skins, cameras,
// lights, animations, the extensions named, and the rest framing (pose.h).
#include <algorithm>
#include <cmath>

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/rotation.h"
#include "gltf/gltf_builder.h"
#include "gltf/gltf_checks.h"
#include "scene/animation_pointer.h"
#include "scene/geometry.h"
#include "scene/pose.h"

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

}  // namespace

void SceneBuilder::charge(std::uint64_t& used, std::uint64_t limit, std::uint64_t amount, const char* name,
                          const std::string& where, const std::string& what) const {
  if (amount > limit || used > limit - amount)
    fail(where, what + " would take the model past the limit of " + std::to_string(limit) + " " + name + " (--limit " +
                    name + "=N raises it)");
  used += amount;
}

namespace {

constexpr const char* kInstancing = "EXT_mesh_gpu_instancing";

// The node's EXT_mesh_gpu_instancing attributes object; nullptr without one (the pre-pass checked its
// shape and accessors).
const tinygltf::Value* instancingAttributes(const tinygltf::Node& node) {
  const auto it = node.extensions.find(kInstancing);
  if (it == node.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes")) return nullptr;
  const tinygltf::Value& attributes = it->second.Get("attributes");
  return attributes.IsObject() && !attributes.Keys().empty() ? &attributes : nullptr;
}

}  // namespace

std::uint64_t SceneBuilder::instanceCount(int node) const {
  const tinygltf::Value* attributes = instancingAttributes(model_.nodes[static_cast<std::size_t>(node)]);
  if (!attributes) return 1;
  const tinygltf::Value& first = attributes->Get(attributes->Keys().front());
  const std::string where = indexed("nodes", node) + ".extensions." + kInstancing + ".attributes";
  if (!first.IsInt()) fail(where, "an attribute is not an accessor index");
  return accessors_.accessorAt(first.GetNumberAsInt(), where).count;
}

void SceneBuilder::buildInstances(Scene& scene) {
  for (int n : scene.drawnNodes) {
    const tinygltf::Value* attributes = instancingAttributes(model_.nodes[static_cast<std::size_t>(n)]);
    if (!attributes) continue;
    const std::string where = indexed("nodes", n) + ".extensions." + kInstancing + ".attributes";
    const auto count = static_cast<std::size_t>(instanceCount(n));
    const std::vector<int> floats{TINYGLTF_COMPONENT_TYPE_FLOAT};
    const auto read = [&](const std::string& name, int type, const std::vector<int>& componentTypes) {
      const std::string at = where + "." + name;
      const tinygltf::Value& index = attributes->Get(name);
      if (!index.IsInt()) fail(at, "is not an accessor index");
      std::vector<float> values = accessors_.readFloats(index.GetNumberAsInt(), {type}, componentTypes, true, at);
      for (float v : values)
        if (!std::isfinite(v)) fail(at, "a value is not finite");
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
          if (!unit) fail(where + ".ROTATION", "instance " + std::to_string(i) + " is a zero quaternion");
          node.instances[i].rotation = *unit;
        }
      } else if (name == "SCALE") {
        const std::vector<float> s = read(name, TINYGLTF_TYPE_VEC3, floats);
        for (std::size_t i = 0; i < count; ++i) node.instances[i].scale = glm::make_vec3(&s[3 * i]);
      } else if (name.rfind('_', 0) == 0) {
        const tinygltf::Value& index = attributes->Get(name);
        const tinygltf::Accessor& accessor = accessors_.accessorAt(index.GetNumberAsInt(), where + "." + name);
        InstanceAttribute custom;
        custom.name = name;
        custom.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        custom.values =
            accessors_.readFloats(index.GetNumberAsInt(),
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

void SceneBuilder::chargeDrawing(const Scene& scene) {
  for (int n : scene.drawnNodes) {
    const tinygltf::Mesh& mesh = model_.meshes[static_cast<std::size_t>(scene.nodes[n].mesh)];
    const bool instanced = instancingAttributes(model_.nodes[static_cast<std::size_t>(n)]) != nullptr;
    const std::uint64_t copies = instanceCount(n);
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
      if (counted < 0 || static_cast<std::size_t>(counted) >= model_.accessors.size()) continue;
      const std::uint64_t each = mode < kTriangles ? 0 : triangleCount(mode, model_.accessors[counted].count);
      if (!instanced) {
        const std::string by = " (drawn by " + indexed("nodes", n) + ")";
        charge(drawCalls_, limits_.drawCalls, 1, "draw-calls", where, "drawing it" + by);
        charge(triangles_, limits_.triangles, each, "triangles", where,
               "its " + std::to_string(each) + " triangles" + by);
        continue;
      }
      // Every instance counts as a node drawing the primitive would: its triangles, its vertices and a
      // draw (the frame holds per-instance matrices), the triangles first (the largest multiple).
      const std::string by = " (drawn by " + indexed("nodes", n) + ", " + std::to_string(copies) + " instances)";
      charge(triangles_, limits_.triangles, times(each, limits_.triangles), "triangles", where,
             "its " + std::to_string(each) + " x " + std::to_string(copies) + " triangles" + by);
      if (position->second >= 0 && static_cast<std::size_t>(position->second) < model_.accessors.size()) {
        const std::uint64_t vertices = model_.accessors[static_cast<std::size_t>(position->second)].count;
        charge(vertices_, limits_.vertices, times(vertices, limits_.vertices), "vertices", where,
               "its " + std::to_string(vertices) + " x " + std::to_string(copies) + " instanced vertices" + by);
      }
      charge(drawCalls_, limits_.drawCalls, times(1, limits_.drawCalls), "draw-calls", where, "drawing it" + by);
    }
  }
}

// Depth-first from the roots without recursion (a hostile file can nest deeply). The pre-pass refuses
// cycles and nodes with two parents (NODE_LOOP, NODE_PARENT_OVERRIDE); the walk still stops at one, as
// it would not end otherwise.
void SceneBuilder::traverse(Scene& scene) {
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
      fail(indexed("scenes", scene.sceneIndex) + ".nodes", "node " + std::to_string(root) + " is listed twice");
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
        fail(where, "node " + std::to_string(child) + " is its own ancestor (a cycle)");
      if (state[static_cast<std::size_t>(child)] == State::Done ||
          scene.nodes[static_cast<std::size_t>(child)].parent != frame.node)
        fail(where, "node " + std::to_string(child) + " has more than one parent");
      visit(child);
      stack.push_back({child, 0});
    }
  }
}

Transform SceneBuilder::restTransform(const tinygltf::Node& node, int index) const {
  const std::string where = indexed("nodes", index);
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16 || !allFinite(node.matrix)) fail(where + ".matrix", "must be 16 finite numbers");
    return glm::mat4(glm::make_mat4(node.matrix.data()));  // glTF and GLM are both column-major
  }
  TRS t;
  if (!node.translation.empty()) {
    if (node.translation.size() != 3 || !allFinite(node.translation))
      fail(where + ".translation", "must be 3 finite numbers");
    t.translation = glm::vec3(glm::make_vec3(node.translation.data()));
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4 || !allFinite(node.rotation)) fail(where + ".rotation", "must be 4 finite numbers");
    const auto unit = normalizedRotation(quatFromGltf(node.rotation.data()));
    if (!unit) fail(where + ".rotation", "is a zero quaternion");
    t.rotation = *unit;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3 || !allFinite(node.scale)) fail(where + ".scale", "must be 3 finite numbers");
    t.scale = glm::vec3(glm::make_vec3(node.scale.data()));
  }
  return t;
}

void SceneBuilder::buildNodes(Scene& scene) {
  const int count = static_cast<int>(model_.nodes.size());
  scene.nodes.resize(model_.nodes.size());
  const auto reference = [&](int value, std::size_t size, const std::string& where, const char* what) {
    if (value < -1 || value >= static_cast<int>(size))
      fail(where, std::string(what) + " index " + std::to_string(value) + " is out of range (the file has " +
                      std::to_string(size) + ")");
    return value;
  };
  for (int i = 0; i < count; ++i) {
    const tinygltf::Node& source = model_.nodes[static_cast<std::size_t>(i)];
    const std::string where = indexed("nodes", i);
    Node& node = scene.nodes[static_cast<std::size_t>(i)];
    node.name = source.name;
    node.rest = restTransform(source, i);
    node.mesh = reference(source.mesh, model_.meshes.size(), where + ".mesh", "mesh");
    node.skin = reference(source.skin, model_.skins.size(), where + ".skin", "skin");
    node.camera = reference(source.camera, model_.cameras.size(), where + ".camera", "camera");
    // One that is not an object is drawn without (the pre-pass reports TYPE_MISMATCH).
    if (const auto it = source.extensions.find("KHR_lights_punctual");
        it != source.extensions.end() && it->second.IsObject()) {
      const tinygltf::Value& light = it->second.Get("light");
      const std::string at = where + ".extensions.KHR_lights_punctual.light";
      if (!light.IsNumber() || light.GetNumberAsDouble() != std::floor(light.GetNumberAsDouble()))
        fail(at, "must be a light index");
      node.light = reference(static_cast<int>(std::clamp(light.GetNumberAsDouble(), -2.0, 1e9)), model_.lights.size(),
                             at, "light");
    }
    for (double w : source.weights) {
      if (!std::isfinite(w)) fail(where + ".weights", "must be finite numbers");
      node.weights.push_back(static_cast<float>(w));
    }
    for (std::size_t c = 0; c < source.children.size(); ++c) {
      const int child = source.children[c];
      if (child < 0 || child >= count)
        fail(where + ".children[" + std::to_string(c) + "]", "node index " + std::to_string(child) +
                                                                 " is out of range (the file has " +
                                                                 std::to_string(count) + " nodes)");
      node.children.push_back(child);
    }
  }
  for (int i = 0; i < count; ++i)
    for (int child : scene.nodes[static_cast<std::size_t>(i)].children) {
      Node& c = scene.nodes[static_cast<std::size_t>(child)];
      if (c.parent < 0) c.parent = i;  // a second parent is refused when the traversal meets it
    }
}

int SceneBuilder::chooseScene() const {
  const std::string& wanted = options_.scene;
  const int count = static_cast<int>(model_.scenes.size());
  if (model_.defaultScene >= count)
    fail("scene", "scene index " + std::to_string(model_.defaultScene) + " is out of range (the file has " +
                      std::to_string(count) + " scenes)");
  if (wanted.empty()) return model_.defaultScene >= 0 ? model_.defaultScene : (count == 0 ? -1 : 0);
  if (const int index = parseIndex(wanted); index >= 0 && index < count) return index;
  for (int i = 0; i < count; ++i)
    if (model_.scenes[static_cast<std::size_t>(i)].name == wanted) return i;
  std::string choices;
  for (int i = 0; i < count; ++i) {
    const std::string& name = model_.scenes[static_cast<std::size_t>(i)].name;
    choices += (i ? ", " : "") + std::to_string(i) + (name.empty() ? "" : " (" + name + ")");
  }
  throw InputError(
      path_, "--scene",
      "no scene " + wanted + " in the file; it has " + (count ? std::to_string(count) + ": " + choices : "none"));
}

void SceneBuilder::buildSkins(Scene& scene) {
  for (int s = 0; s < static_cast<int>(model_.skins.size()); ++s) {
    const tinygltf::Skin& source = model_.skins[static_cast<std::size_t>(s)];
    const std::string where = indexed("skins", s);
    Skin skin;
    skin.name = source.name;
    skin.joints = source.joints;  // node indices the pre-pass checked (UNRESOLVED_REFERENCE)
    skin.skeleton = source.skeleton;
    skin.inverseBindMatrices.assign(skin.joints.size(), glm::mat4(1.0f));
    if (source.inverseBindMatrices >= 0) {
      const std::string at = where + ".inverseBindMatrices";
      const std::vector<float> m = accessors_.readFloats(source.inverseBindMatrices, {TINYGLTF_TYPE_MAT4},
                                                         {TINYGLTF_COMPONENT_TYPE_FLOAT}, false, at);
      if (m.size() / 16 < skin.joints.size())
        fail(at, "has " + std::to_string(m.size() / 16) + " matrices for " + std::to_string(skin.joints.size()) +
                     " joints");
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        for (std::size_t k = 0; k < 16; ++k)
          if (!std::isfinite(m[16 * j + k])) fail(at, "matrix " + std::to_string(j) + " is not finite");
        skin.inverseBindMatrices[j] = glm::make_mat4(&m[16 * j]);
      }
    }
    scene.skins.push_back(std::move(skin));
  }
}

void SceneBuilder::buildCameras(Scene& scene) {
  for (int c = 0; c < static_cast<int>(model_.cameras.size()); ++c) {
    const tinygltf::Camera& source = model_.cameras[static_cast<std::size_t>(c)];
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
      if (camera.zfar <= camera.znear) fail(where + ".orthographic.zfar", "must be greater than znear");
    } else {
      const auto& p = source.perspective;
      camera.yfov = static_cast<float>(p.yfov);
      camera.aspectRatio = static_cast<float>(p.aspectRatio);  // 0 when absent
      camera.znear = static_cast<float>(p.znear);
      camera.zfar = static_cast<float>(p.zfar);  // 0 when absent: infinite
      if (camera.zfar > 0 && camera.zfar <= camera.znear)
        fail(where + ".perspective.zfar", "must be greater than znear");
    }
    scene.cameras.push_back(std::move(camera));
  }
}

void SceneBuilder::buildLights(Scene& scene) {
  for (int l = 0; l < static_cast<int>(model_.lights.size()); ++l) {
    const tinygltf::Light& source = model_.lights[static_cast<std::size_t>(l)];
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
      fail(where + ".type", "\"" + source.type + "\" is not directional, point or spot");
    if (!source.color.empty()) {
      if (source.color.size() != 3 || !allFinite(source.color)) fail(where + ".color", "must be 3 finite numbers");
      light.color = glm::vec3(glm::make_vec3(source.color.data()));
    }
    if (!std::isfinite(source.intensity) || source.intensity < 0) fail(where + ".intensity", "must be a number >= 0");
    light.intensity = static_cast<float>(source.intensity);
    if (!std::isfinite(source.range) || source.range < 0) fail(where + ".range", "must be a positive number");
    light.range = static_cast<float>(source.range);
    if (light.type == LightType::Spot) {
      const double inner = source.spot.innerConeAngle, outer = source.spot.outerConeAngle;
      if (!(inner >= 0 && inner < outer && outer <= 1.5707963267948966))
        fail(where + ".spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
      light.innerConeAngle = static_cast<float>(inner);
      light.outerConeAngle = static_cast<float>(outer);
    }
    scene.lights.push_back(std::move(light));
  }
}

bool SceneBuilder::pointerChannel(const tinygltf::AnimationChannel& source, AnimationChannel& channel) const {
  const auto extension = source.target_extensions.find("KHR_animation_pointer");
  if (extension == source.target_extensions.end() || !extension->second.Has("pointer")) return false;
  channel.pointer = extension->second.Get("pointer").Get<std::string>();
  const auto tokens = pointerTokens(channel.pointer);
  const auto match = tokens ? matchPointer(*tokens) : std::nullopt;
  if (!match) return false;
  channel.field = match->property->field;
  switch (channel.field) {
    case AnimationField::NodeTranslation: channel.path = AnimationPath::Translation; break;
    case AnimationField::NodeRotation: channel.path = AnimationPath::Rotation; break;
    case AnimationField::NodeScale: channel.path = AnimationPath::Scale; break;
    case AnimationField::NodeWeights: channel.path = AnimationPath::Weights; break;
    default: channel.path = AnimationPath::Pointer;
  }
  if (channel.path == AnimationPath::Pointer) {
    channel.target = match->index;
    channel.slot = match->property->slot;
  } else {
    channel.node = match->index;
  }
  return true;
}

void SceneBuilder::buildAnimations(Scene& scene) {
  for (int a = 0; a < static_cast<int>(model_.animations.size()); ++a) {
    const tinygltf::Animation& source = model_.animations[static_cast<std::size_t>(a)];
    const std::string where = indexed("animations", a);
    Animation animation;
    animation.name = source.name;
    // The value count each sampler needs depends on the path of the channels that use it.
    std::vector<int> components(source.samplers.size(), 0);
    std::vector<AnimationPath> paths(source.samplers.size(), AnimationPath::Translation);
    for (std::size_t c = 0; c < source.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = source.channels[c];
      const std::string at = where + ".channels[" + std::to_string(c) + "]";
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(source.samplers.size()))
        fail(at + ".sampler", "sampler index " + std::to_string(ch.sampler) + " is out of range");
      AnimationChannel channel;
      channel.sampler = ch.sampler;
      if (ch.target_path == "pointer") {
        if (!pointerChannel(ch, channel)) continue;
      } else if (ch.target_node == -1) {
        continue;  // no node: glTF 3.11 says the channel is ignored
      } else {
        channel.node = ch.target_node;
        channel.path = ch.target_path == "translation" ? AnimationPath::Translation
                       : ch.target_path == "rotation"  ? AnimationPath::Rotation
                       : ch.target_path == "scale"     ? AnimationPath::Scale
                                                       : AnimationPath::Weights;
        if (ch.target_path != "translation" && ch.target_path != "rotation" && ch.target_path != "scale" &&
            ch.target_path != "weights") {
          warn(at + ".target.path", "\"" + ch.target_path + "\" is not animated by quatview; channel ignored");
          continue;
        }
      }
      if (channel.node != -1 && (channel.node < 0 || channel.node >= static_cast<int>(scene.nodes.size())))
        fail(at + ".target.node", "node index " + std::to_string(channel.node) + " is out of range");
      int n = 0;
      if (channel.path == AnimationPath::Pointer) {
        n = pointerComponents(channel.field);
      } else if (channel.path == AnimationPath::Translation) {
        channel.path = AnimationPath::Translation;
        n = 3;
      } else if (channel.path == AnimationPath::Rotation) {
        n = 4;
      } else if (channel.path == AnimationPath::Scale) {
        n = 3;
      } else {
        const std::string node = channel.pointer.empty() ? at + ".target.node" : at;
        const int mesh = scene.nodes[static_cast<std::size_t>(channel.node)].mesh;
        if (mesh < 0) fail(node, "a weights channel needs a node with a mesh");
        const tinygltf::Mesh& m = model_.meshes[static_cast<std::size_t>(mesh)];
        n = m.primitives.empty() ? 0 : static_cast<int>(m.primitives.front().targets.size());
        if (n == 0) fail(node, "a weights channel needs a mesh with morph targets");
      }
      const auto s = static_cast<std::size_t>(ch.sampler);
      if (components[s] != 0 && (components[s] != n || paths[s] != channel.path))
        fail(at + ".sampler", "sampler " + std::to_string(ch.sampler) + " is used for different paths");
      components[s] = n;
      paths[s] = channel.path;
      animation.channels.push_back(channel);
    }
    bool first = true;
    for (std::size_t s = 0; s < source.samplers.size(); ++s) {
      const tinygltf::AnimationSampler& src = source.samplers[s];
      const std::string at = where + ".samplers[" + std::to_string(s) + "]";
      AnimationSampler sampler;
      if (src.interpolation == "STEP")
        sampler.interpolation = SamplerInterpolation::Step;
      else if (src.interpolation == "CUBICSPLINE")
        sampler.interpolation = SamplerInterpolation::CubicSpline;
      else if (src.interpolation.empty() || src.interpolation == "LINEAR")
        sampler.interpolation = SamplerInterpolation::Linear;
      else
        fail(at + ".interpolation", "\"" + src.interpolation + "\" is not STEP, LINEAR or CUBICSPLINE");
      sampler.components = std::max(components[s], 1);
      if (components[s] == 0) {  // unused by any channel quatview animates: kept empty
        animation.samplers.push_back(std::move(sampler));
        continue;
      }
      sampler.times = accessors_.readFloats(src.input, {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false,
                                            at + ".input");
      if (sampler.times.empty()) fail(at + ".input", "has no key times");
      std::size_t unordered = 0;  // the first key not after the one before it; 0 for none
      for (std::size_t k = 0; k < sampler.times.size(); ++k) {
        if (!std::isfinite(sampler.times[k]) || sampler.times[k] < 0)
          fail(at + ".input", "key time " + std::to_string(k) + " is not a finite number >= 0");
        if (k > 0 && !(sampler.times[k] > sampler.times[k - 1]) && unordered == 0) unordered = k;
      }
      if (unordered > 0) {
        // It cannot be sampled (glTF 3.11 needs increasing times; an accessor without a bufferView gives
        // zeros): the file is drawn, and the animation keeps its index with nothing to play.
        warn(at + ".input", "key times are not strictly increasing (key " + std::to_string(unordered) + "); " + where +
                                " is left out");
        animation = Animation();
        animation.name = source.name;
        break;
      }
      const bool rotation = paths[s] == AnimationPath::Rotation, weights = paths[s] == AnimationPath::Weights;
      const int type = weights              ? TINYGLTF_TYPE_SCALAR
                       : components[s] == 1 ? TINYGLTF_TYPE_SCALAR
                       : components[s] == 2 ? TINYGLTF_TYPE_VEC2
                       : components[s] == 4 ? TINYGLTF_TYPE_VEC4
                                            : TINYGLTF_TYPE_VEC3;
      std::vector<int> types{TINYGLTF_COMPONENT_TYPE_FLOAT};
      if (rotation || weights)  // glTF 3.11 and KHR_mesh_quantization: normalised integers allowed
        types.insert(types.end(), {TINYGLTF_COMPONENT_TYPE_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                                   TINYGLTF_COMPONENT_TYPE_SHORT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT});
      sampler.values = accessors_.readFloats(src.output, {type}, types, true, at + ".output");
      const std::size_t perKey = static_cast<std::size_t>(sampler.components) *
                                 (sampler.interpolation == SamplerInterpolation::CubicSpline ? 3 : 1);
      if (sampler.values.size() != sampler.times.size() * perKey)
        fail(at + ".output", "has " + std::to_string(sampler.values.size()) + " values; " +
                                 std::to_string(sampler.times.size()) + " keys need " +
                                 std::to_string(sampler.times.size() * perKey));
      for (float v : sampler.values)
        if (!std::isfinite(v)) fail(at + ".output", "a value is not finite");
      animation.start = first ? sampler.times.front() : std::min(animation.start, sampler.times.front());
      animation.end = first ? sampler.times.back() : std::max(animation.end, sampler.times.back());
      first = false;
      animation.samplers.push_back(std::move(sampler));
    }
    scene.animations.push_back(std::move(animation));
  }
}

std::size_t SceneBuilder::variantCount() const {
  const auto it = model_.extensions.find("KHR_materials_variants");
  if (it == model_.extensions.end() || !it->second.IsObject() || !it->second.Has("variants")) return 0;
  return it->second.Get("variants").ArrayLen();
}

void SceneBuilder::buildVariants(Scene& scene) const {
  if (variantCount() == 0) return;
  const tinygltf::Value& variants = model_.extensions.at("KHR_materials_variants").Get("variants");
  for (int v = 0; v < static_cast<int>(variants.ArrayLen()); ++v) {
    const tinygltf::Value& name = variants.Get(v).Get("name");
    scene.variants.push_back({name.IsString() ? name.Get<std::string>() : std::string()});
  }
}

void SceneBuilder::listExtensions(Scene& scene) {
  for (const std::string& name : model_.extensionsUsed) {
    ExtensionUse use;
    use.name = name;
    use.required = std::find(model_.extensionsRequired.begin(), model_.extensionsRequired.end(), name) !=
                   model_.extensionsRequired.end();
    use.drawn = isDrawnExtension(name);
    use.decoded = isDecodedExtension(name);
    if (!use.drawn)
      warn("extensionsUsed", "the file uses " + name + ", which quatview does not draw; drawn without it");
    scene.extensions.push_back(std::move(use));
  }
}

Scene SceneBuilder::build() {
  Scene scene;
  buildNodes(scene);
  for (const tinygltf::Scene& s : model_.scenes) scene.scenes.push_back({s.name, s.nodes});
  scene.sceneIndex = chooseScene();
  if (scene.sceneIndex >= 0) {
    const tinygltf::Scene& source = model_.scenes[static_cast<std::size_t>(scene.sceneIndex)];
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
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
      if (scene.nodes[i].parent < 0) scene.roots.push_back(static_cast<int>(i));
  }
  traverse(scene);
  chargeDrawing(scene);
  buildInstances(scene);

  // Materials first: a primitive's generated tangents follow its material's textures.
  for (int i = 0; i < static_cast<int>(model_.materials.size()); ++i) scene.materials.push_back(buildMaterial(i));
  // Only meshes the drawn scene uses are read; the others keep their slot, empty.
  scene.meshes.resize(model_.meshes.size());
  std::vector<bool> built(model_.meshes.size(), false);
  for (int n : scene.drawnNodes) {
    const auto m = static_cast<std::size_t>(scene.nodes[static_cast<std::size_t>(n)].mesh);
    if (!built[m]) scene.meshes[m] = buildMesh(static_cast<int>(m), scene.materials, scene.stats);
    built[m] = true;
  }
  for (int i = 0; i < static_cast<int>(model_.textures.size()); ++i)
    scene.textures.push_back(buildTexture(i, scene.textures));
  buildSkins(scene);
  buildCameras(scene);
  buildLights(scene);
  buildAnimations(scene);
  buildVariants(scene);
  listExtensions(scene);
  scene.framing = poseFraming(scene, restPose(scene));
  if (scene.framing.bounds.empty()) warn("scene", "nothing to draw: no vertices in the scene");
  return scene;
}

}  // namespace quatview
