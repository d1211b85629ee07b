#pragma once
// A pose: what the asset looks like at one moment. Computed per frame from the asset's rest transforms
// and, optionally, one animation sampled at a time; the renderer draws an asset at a pose. GL-free.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace quatview {

struct Pose {
  std::vector<Transform> local;                // per node: the rest transform with the animated channels
  std::vector<glm::mat4> world;                // per node: parent world * local (identity off the drawn scene)
  std::vector<std::vector<float>> weights;     // per node with a mesh: morph weights (animated, else the
                                               // node's, else the mesh's); empty for others
  std::vector<std::vector<glm::mat4>> joints;  // per skin: world(joint) * inverseBindMatrix
  // KHR_animation_pointer: per material, light and camera, the asset's with the animated properties;
  // each empty (the asset's stand) unless the animation has a pointer channel to one of that kind.
  std::vector<Material> materials;
  std::vector<Light> lights;
  std::vector<SceneCamera> cameras;
};

// What the renderer draws at `pose`: the pose's material, light or camera where it animates them, else the
// asset's. The index must be in range.
inline const Material& materialAt(const Scene& scene, const Pose& pose, std::size_t i) {
  return pose.materials.empty() ? scene.materials[i] : pose.materials[i];
}
inline const Light& lightAt(const Scene& scene, const Pose& pose, std::size_t i) {
  return pose.lights.empty() ? scene.lights[i] : pose.lights[i];
}
inline const SceneCamera& cameraAt(const Scene& scene, const Pose& pose, std::size_t i) {
  return pose.cameras.empty() ? scene.cameras[i] : pose.cameras[i];
}

// The asset at rest: every node at its file transform, the default weights.
Pose restPose(const Scene& scene);

// The asset with `animation` (an index into scene.animations, or -1 for none) sampled at `time`
// seconds (clamped to the animation's range, glTF Appendix C).
Pose poseAt(const Scene& scene, int animation, double time);

// The same into `pose`, reusing its storage: after the first frame no allocation (the viewer's call).
void poseAt(const Scene& scene, int animation, double time, Pose& pose);

// Recomputes world, weights and joints from `pose.local` (after changing it by hand). Weights already
// in the pose are kept where they have the mesh's target count; others get the defaults. A pose made
// for another scene (other node count) starts from the rest transforms.
void updatePose(const Scene& scene, Pose& pose);

// EXT_mesh_gpu_instancing: each instance's world matrix, the node's `world` times the instance's
// T * R * S (the product the node path forms for a child node with the instance's transform, so an
// instance draws as such a node does). A skinned primitive follows its joints only and is drawn once:
// the node's transform, which the instances are relative to, is ignored for it (glTF 3.7.3).
std::vector<glm::mat4> instanceWorldMatrices(const Node& node, const glm::mat4& world);

// The framing (core/framing.h fitFraming) of every drawn vertex at `pose`, placed as the renderer draws
// it: morphed by the pose's weights, then skinned by its joints or moved by its node's world matrix.
// Scene::framing is poseFraming(scene, restPose(scene)).
Framing poseFraming(const Scene& scene, const Pose& pose);
// The same over the nodes `only` marks (node_visibility.h): a part of the model framed alone.
Framing poseFraming(const Scene& scene, const Pose& pose, const std::vector<bool>& only);

// The framing that holds every drawn vertex, placed as poseFraming places it, over the whole of
// `animation`, sampled at its keys and between them; scene.framing (the rest framing) for -1. Parts the animation does
// not move are visited once. Bounded work: past about 2^24 moving vertex positions the samples between keys, then keys
// themselves (evenly), are dropped.
Framing animationFraming(const Scene& scene, int animation);

}  // namespace quatview
