#include "scene/pose.h"

#include <algorithm>
#include <cstddef>

#include "scene/animation.h"

namespace quatview {
namespace {

bool hasMesh(const Scene& scene, const Node& node) {
  return node.mesh >= 0 && static_cast<std::size_t>(node.mesh) < scene.meshes.size();
}

// How many morph weights a mesh takes: its default weights, or its primitives' targets if more.
std::size_t targetCount(const Mesh& mesh) {
  std::size_t count = mesh.weights.size();
  for (const Primitive& primitive : mesh.primitives) count = std::max(count, primitive.targets.size());
  return count;
}

// The node's own weights, else its mesh's, padded with zeros to the target count.
void defaultWeights(const Scene& scene, const Node& node, std::vector<float>& out) {
  const Mesh& mesh = scene.meshes[node.mesh];
  const std::vector<float>& source = node.weights.empty() ? mesh.weights : node.weights;
  out.assign(targetCount(mesh), 0.0f);
  std::copy_n(source.begin(), std::min(out.size(), source.size()), out.begin());
}

void resetToRest(const Scene& scene, Pose& pose) {
  const std::size_t n = scene.nodes.size();
  pose.local.resize(n);
  pose.weights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = scene.nodes[i];
    pose.local[i] = node.rest;
    if (hasMesh(scene, node))
      defaultWeights(scene, node, pose.weights[i]);
    else
      pose.weights[i].clear();
  }
}

// ---- Vertices at a pose, for the framings --------------------------------------------------------

// What moves while `animation` plays: per node, whether its world matrix or its weights change.
struct Motion {
  std::vector<char> transform, weights;
};

Motion motionOf(const Scene& scene, const Animation& animation) {
  Motion motion{std::vector<char>(scene.nodes.size(), 0), std::vector<char>(scene.nodes.size(), 0)};
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.path == AnimationPath::Pointer) continue;  // materials, lights, cameras: no vertex moves
    if (channel.node < 0 || static_cast<std::size_t>(channel.node) >= scene.nodes.size()) continue;
    (channel.path == AnimationPath::Weights ? motion.weights : motion.transform)[channel.node] = 1;
  }
  for (int n : scene.traversal) {  // parents first: a moving parent moves its children
    const int parent = scene.nodes[n].parent;
    if (parent >= 0 && motion.transform[parent]) motion.transform[n] = 1;
  }
  return motion;
}

// Whether the renderer draws `primitive` of `node` by the node's skin (renderer.cpp: the node has a skin
// and the primitive JOINTS_0 and WEIGHTS_0), else by the node's world matrix.
bool drawnBySkin(const Scene& scene, const Node& node, const Primitive& primitive) {
  return node.skin >= 0 && static_cast<std::size_t>(node.skin) < scene.skins.size() &&
         primitive.find(Attribute::Joints, 0) && primitive.find(Attribute::Weights, 0);
}

bool drawnNodeMoves(const Scene& scene, const Motion& motion, int n) {
  const Node& node = scene.nodes[n];
  if (motion.weights[n]) return true;
  for (const Primitive& primitive : scene.meshes[node.mesh].primitives) {
    if (!drawnBySkin(scene, node, primitive)) {
      if (motion.transform[n]) return true;
      continue;
    }
    // A skinned mesh follows its joints only; its own node's transform is ignored (glTF 3.7.3).
    const std::vector<int>& joints = scene.skins[node.skin].joints;
    if (std::any_of(joints.begin(), joints.end(), [&](int joint) { return motion.transform[joint] != 0; })) return true;
  }
  return false;
}

// Calls visit(position) for every vertex of drawn node n at `pose`, world space, as mesh.vert computes
// it: morphed by the node's weights (a zero weight adds nothing), then moved by the weighted joint
// matrices of JOINTS_0/WEIGHTS_0 and JOINTS_1/WEIGHTS_1 (a missing stream reads as zeros) or, for a
// primitive not drawn by its skin, by the node's world matrix (by each instance's, for an instanced
// node: every vertex once per instance).
template <typename Visit>
void visitPositions(const Scene& scene, const Pose& pose, int n, Visit&& visit) {
  const Node& node = scene.nodes[n];
  const std::vector<float>& weights = pose.weights[n];
  const std::vector<glm::mat4> instanceWorlds = instanceWorldMatrices(node, pose.world[n]);
  for (const Primitive& primitive : scene.meshes[node.mesh].primitives) {
    if (primitive.streams.empty()) continue;
    const VertexStream& positions = primitive.positions();
    const std::size_t width = static_cast<std::size_t>(positions.components), count = primitive.vertexCount();
    if (width < 3) continue;
    const std::size_t targets = std::min(primitive.targets.size(), weights.size());
    const bool skinned =
        drawnBySkin(scene, node, primitive) && static_cast<std::size_t>(node.skin) < pose.joints.size();
    const std::vector<glm::mat4>* jointMatrices = skinned ? &pose.joints[node.skin] : nullptr;
    const VertexStream* jointSets[2] = {primitive.find(Attribute::Joints, 0), primitive.find(Attribute::Joints, 1)};
    const VertexStream* weightSets[2] = {primitive.find(Attribute::Weights, 0), primitive.find(Attribute::Weights, 1)};
    for (std::size_t v = 0; v < count; ++v) {
      glm::vec3 p(positions.values[v * width], positions.values[v * width + 1], positions.values[v * width + 2]);
      for (std::size_t k = 0; k < targets; ++k)
        if (weights[k] != 0.0f && v < primitive.targets[k].position.size())
          p += weights[k] * primitive.targets[k].position[v];
      if (!skinned) {
        if (node.instances.empty()) {
          visit(glm::vec3(pose.world[n] * glm::vec4(p, 1.0f)));
          continue;
        }
        for (const glm::mat4& instance : instanceWorlds) visit(glm::vec3(instance * glm::vec4(p, 1.0f)));
        continue;
      }
      glm::mat4 skin(0.0f);
      for (int set = 0; set < 2; ++set) {
        const VertexStream* jointWeights = weightSets[set];
        if (!jointWeights) continue;
        const VertexStream* joints = jointSets[set];
        const auto ww = static_cast<std::size_t>(jointWeights->components);
        const auto jw = joints ? static_cast<std::size_t>(joints->components) : 0;
        for (std::size_t c = 0; c < ww && c < 4; ++c) {
          const float w = jointWeights->values[v * ww + c];
          const auto j = c < jw ? static_cast<std::size_t>(joints->values[v * jw + c]) : std::size_t{0};
          if (w != 0.0f && j < jointMatrices->size()) skin += w * (*jointMatrices)[j];
        }
      }
      visit(glm::vec3(skin * glm::vec4(p, 1.0f)));
    }
  }
}

// Budget of moving vertex positions animationFraming computes per pass.
constexpr std::size_t kFramingBudget = std::size_t{1} << 24;
// Samples between two consecutive key times (a spline can overshoot between keys).
constexpr std::size_t kSamplesBetweenKeys = 3;

// The times animationFraming samples: every key time of the animation and kSamplesBetweenKeys between
// each two, fewer when `movingVertices` would exceed the budget.
std::vector<double> framingTimes(const Animation& animation, std::size_t movingVertices) {
  std::vector<double> keys;
  for (const AnimationSampler& sampler : animation.samplers)
    keys.insert(keys.end(), sampler.times.begin(), sampler.times.end());
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  if (keys.empty()) keys.push_back(animation.start);
  const std::size_t allowed = std::max<std::size_t>(kFramingBudget / std::max<std::size_t>(movingVertices, 1), 2);
  const std::size_t withBetween = keys.size() + (keys.size() - 1) * kSamplesBetweenKeys;
  if (withBetween <= allowed) {
    std::vector<double> times;
    times.reserve(withBetween);
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
      for (std::size_t s = 0; s <= kSamplesBetweenKeys; ++s)
        times.push_back(keys[i] + (keys[i + 1] - keys[i]) * static_cast<double>(s) / (kSamplesBetweenKeys + 1));
    times.push_back(keys.back());
    return times;
  }
  if (keys.size() <= allowed) return keys;
  std::vector<double> times(allowed);
  for (std::size_t i = 0; i < allowed; ++i) times[i] = keys[i * (keys.size() - 1) / (allowed - 1)];
  return times;
}

}  // namespace

std::vector<glm::mat4> instanceWorldMatrices(const Node& node, const glm::mat4& world) {
  std::vector<glm::mat4> out;
  out.reserve(node.instances.size());
  for (const TRS& instance : node.instances) out.push_back(world * instance.toMatrix());
  return out;
}

void updatePose(const Scene& scene, Pose& pose) {
  const std::size_t n = scene.nodes.size();
  if (pose.local.size() != n) resetToRest(scene, pose);
  pose.weights.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Node& node = scene.nodes[i];
    if (!hasMesh(scene, node))
      pose.weights[i].clear();
    else if (pose.weights[i].size() != targetCount(scene.meshes[node.mesh]))
      defaultWeights(scene, node, pose.weights[i]);
  }

  pose.world.assign(n, glm::mat4(1.0f));
  for (int i : scene.traversal) {
    const int parent = scene.nodes[i].parent;
    const glm::mat4 local = toMatrix(pose.local[i]);
    pose.world[i] = parent >= 0 ? pose.world[parent] * local : local;
  }

  pose.joints.resize(scene.skins.size());
  for (std::size_t s = 0; s < scene.skins.size(); ++s) {
    const Skin& skin = scene.skins[s];
    std::vector<glm::mat4>& joints = pose.joints[s];
    joints.resize(skin.joints.size());
    for (std::size_t j = 0; j < skin.joints.size(); ++j) {
      const int joint = skin.joints[j];
      const glm::mat4 world = joint >= 0 && static_cast<std::size_t>(joint) < n ? pose.world[joint] : glm::mat4(1.0f);
      joints[j] = j < skin.inverseBindMatrices.size() ? world * skin.inverseBindMatrices[j] : world;
    }
  }
}

Pose restPose(const Scene& scene) {
  Pose pose;
  poseAt(scene, -1, 0.0, pose);
  return pose;
}

Pose poseAt(const Scene& scene, int animation, double time) {
  Pose pose;
  poseAt(scene, animation, time, pose);
  return pose;
}

void poseAt(const Scene& scene, int animation, double time, Pose& pose) {
  resetToRest(scene, pose);
  if (animation >= 0 && static_cast<std::size_t>(animation) < scene.animations.size()) {
    applyAnimation(scene, scene.animations[animation], time, pose);
  } else {
    pose.materials.clear();
    pose.lights.clear();
    pose.cameras.clear();
  }
  updatePose(scene, pose);
}

Framing poseFraming(const Scene& scene, const Pose& pose) {
  return fitFraming([&](auto&& visit) {
    for (int n : scene.drawnNodes)
      if (hasMesh(scene, scene.nodes[n])) visitPositions(scene, pose, n, visit);
  });
}

Framing poseFraming(const Scene& scene, const Pose& pose, const std::vector<bool>& only) {
  return fitFraming([&](auto&& visit) {
    for (int n : scene.drawnNodes)
      if (only[static_cast<std::size_t>(n)] && hasMesh(scene, scene.nodes[n])) visitPositions(scene, pose, n, visit);
  });
}

Framing animationFraming(const Scene& scene, int animation) {
  if (animation < 0 || static_cast<std::size_t>(animation) >= scene.animations.size()) return scene.framing;
  const Animation& clip = scene.animations[animation];
  const Motion motion = motionOf(scene, clip);
  std::vector<int> still, moving;
  std::size_t movingVertices = 0;
  for (int n : scene.drawnNodes) {
    if (!hasMesh(scene, scene.nodes[n])) continue;
    if (drawnNodeMoves(scene, motion, n)) {
      moving.push_back(n);
      for (const Primitive& primitive : scene.meshes[scene.nodes[n].mesh].primitives)
        movingVertices += primitive.vertexCount() * std::max<std::size_t>(scene.nodes[n].instances.size(), 1);
    } else {
      still.push_back(n);
    }
  }
  const std::vector<double> times = framingTimes(clip, movingVertices);
  // Every position at every sampled time; the parts that stay still once.
  Pose pose;
  return fitFraming([&](auto&& visit) {
    poseAt(scene, animation, times.front(), pose);
    for (int n : still) visitPositions(scene, pose, n, visit);
    if (moving.empty()) return;
    for (double time : times) {
      poseAt(scene, animation, time, pose);
      for (int n : moving) visitPositions(scene, pose, n, visit);
    }
  });
}

}  // namespace quatview
