#include "scene/animation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "core/keyframes.h"
#include "core/rotation.h"
#include "scene/animation_pointer.h"

namespace quatview {
namespace {

// Three stored values per key for CUBICSPLINE (in-tangent, value, out-tangent), one otherwise.
std::size_t valuesPerKey(const AnimationSampler& sampler) {
  return sampler.interpolation == SamplerInterpolation::CubicSpline ? 3 : 1;
}

// The stored value of key k (the middle element for CUBICSPLINE); `element` 0/1/2 picks the
// in-tangent, value or out-tangent there.
const float* keyValue(const AnimationSampler& sampler, std::size_t k, std::size_t element = 1) {
  const auto width = static_cast<std::size_t>(sampler.components);
  const std::size_t perKey = valuesPerKey(sampler);
  return sampler.values.data() + (k * perKey + (perKey == 3 ? element : 0)) * width;
}

void copyKey(const AnimationSampler& sampler, std::size_t k, float* out) {
  std::copy_n(keyValue(sampler, k), sampler.components, out);
}

glm::quat rotationOf(const float* xyzw) {
  return quatFromGltf(std::array<double, 4>{xyzw[0], xyzw[1], xyzw[2], xyzw[3]});
}

void storeRotation(const glm::quat& q, float* xyzw) {
  xyzw[0] = q.x;
  xyzw[1] = q.y;
  xyzw[2] = q.z;
  xyzw[3] = q.w;
}

// Hermite basis of Appendix C, tangents scaled by the interval td.
void cubicSpline(const AnimationSampler& sampler, std::size_t k, double u, double td, AnimationPath path, float* out) {
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = td * (u3 - 2 * u2 + u), h01 = -2 * u3 + 3 * u2, h11 = td * (u3 - u2);
  const float* v0 = keyValue(sampler, k, 1);
  const float* b0 = keyValue(sampler, k, 2);
  const float* v1 = keyValue(sampler, k + 1, 1);
  const float* a1 = keyValue(sampler, k + 1, 0);
  const int width = sampler.components;
  std::array<double, 4> rotation{};
  for (int c = 0; c < width; ++c) {
    const double value = h00 * v0[c] + h10 * b0[c] + h01 * v1[c] + h11 * a1[c];
    if (path == AnimationPath::Rotation && c < 4)
      rotation[c] = value;
    else
      out[c] = static_cast<float>(value);
  }
  if (path != AnimationPath::Rotation) return;
  const double norm = std::sqrt(rotation[0] * rotation[0] + rotation[1] * rotation[1] + rotation[2] * rotation[2] +
                                rotation[3] * rotation[3]);
  if (!(norm > 0) || !std::isfinite(norm)) {  // the spline passed through zero: no rotation to normalise
    copyKey(sampler, k, out);
    return;
  }
  for (int c = 0; c < 4; ++c) out[c] = static_cast<float>(rotation[c] / norm);
}

}  // namespace

void sampleInto(const AnimationSampler& sampler, double time, AnimationPath path, float* out) {
  const std::vector<float>& times = sampler.times;
  if (times.empty() || sampler.components <= 0) return;
  if (path == AnimationPath::Rotation && sampler.components != 4) return;
  if (sampler.values.size() < times.size() * valuesPerKey(sampler) * static_cast<std::size_t>(sampler.components))
    return;
  // Clamped outside the range (a NaN time takes the first key).
  if (!(time > times.front())) return copyKey(sampler, 0, out);
  if (time >= times.back()) return copyKey(sampler, times.size() - 1, out);
  // k: the last key at or before `time`; times[k] <= time < times[k + 1].
  const auto next = std::upper_bound(times.begin(), times.end(), time,
                                     [](double t, float key) { return t < static_cast<double>(key); });
  const auto k = static_cast<std::size_t>(next - times.begin()) - 1;
  const double tk = times[k], td = static_cast<double>(times[k + 1]) - tk;
  if (time == tk || sampler.interpolation == SamplerInterpolation::Step) return copyKey(sampler, k, out);
  const double u = (time - tk) / td;
  if (sampler.interpolation == SamplerInterpolation::CubicSpline) return cubicSpline(sampler, k, u, td, path, out);
  const float* v0 = keyValue(sampler, k);
  const float* v1 = keyValue(sampler, k + 1);
  if (path == AnimationPath::Rotation)
    return storeRotation(slerpShortest(rotationOf(v0), rotationOf(v1), static_cast<float>(u)), out);
  for (int c = 0; c < sampler.components; ++c)
    out[c] = static_cast<float>((1 - u) * static_cast<double>(v0[c]) + u * static_cast<double>(v1[c]));
}

std::vector<float> sampleAt(const AnimationSampler& sampler, double time, AnimationPath path) {
  std::vector<float> value(static_cast<std::size_t>(std::max(sampler.components, 0)), 0.0f);
  sampleInto(sampler, time, path, value.data());
  return value;
}

void applyAnimation(const Animation& animation, double time, std::vector<Transform>& local,
                    std::vector<std::vector<float>>& weights) {
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.node < 0 || static_cast<std::size_t>(channel.node) >= local.size()) continue;
    if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= animation.samplers.size()) continue;
    const AnimationSampler& sampler = animation.samplers[channel.sampler];
    if (channel.path == AnimationPath::Weights) {
      if (static_cast<std::size_t>(channel.node) >= weights.size()) continue;
      std::vector<float>& nodeWeights = weights[channel.node];
      nodeWeights.resize(static_cast<std::size_t>(std::max(sampler.components, 0)));
      sampleInto(sampler, time, channel.path, nodeWeights.data());
      continue;
    }
    const std::size_t want = channel.path == AnimationPath::Rotation ? 4 : 3;
    if (channel.path == AnimationPath::Pointer || static_cast<std::size_t>(sampler.components) != want) continue;
    TRS& transform = animatedTrs(local[channel.node]);
    std::array<float, 4> value{};
    switch (channel.path) {
      case AnimationPath::Translation:
        value = {transform.translation.x, transform.translation.y, transform.translation.z, 0};
        sampleInto(sampler, time, channel.path, value.data());
        transform.translation = {value[0], value[1], value[2]};
        break;
      case AnimationPath::Rotation:
        storeRotation(transform.rotation, value.data());
        sampleInto(sampler, time, channel.path, value.data());
        transform.rotation = rotationOf(value.data());
        break;
      case AnimationPath::Scale:
        value = {transform.scale.x, transform.scale.y, transform.scale.z, 0};
        sampleInto(sampler, time, channel.path, value.data());
        transform.scale = {value[0], value[1], value[2]};
        break;
      case AnimationPath::Weights:
      case AnimationPath::Pointer: break;
    }
  }
}

namespace {

// The asset's items into the pose's copy when animated (element by element into the storage of the frame
// before: no allocation in the steady state), else none.
template <typename Items>
void restItems(const Items& asset, bool animated, Items& pose) {
  if (animated)
    pose = asset;
  else
    pose.clear();
}

}  // namespace

void applyAnimation(const Scene& scene, const Animation& animation, double time, Pose& pose) {
  applyAnimation(animation, time, pose.local, pose.weights);
  bool materials = false, lights = false, cameras = false;
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.path != AnimationPath::Pointer) continue;
    const PointerObject object = pointerObject(channel.field);
    materials |= object == PointerObject::Material;
    lights |= object == PointerObject::Light;
    cameras |= object == PointerObject::Camera;
  }
  restItems(scene.materials, materials, pose.materials);
  restItems(scene.lights, lights, pose.lights);
  restItems(scene.cameras, cameras, pose.cameras);
  for (const AnimationChannel& channel : animation.channels) {
    if (channel.path != AnimationPath::Pointer) continue;
    if (channel.sampler < 0 || static_cast<std::size_t>(channel.sampler) >= animation.samplers.size()) continue;
    const AnimationSampler& sampler = animation.samplers[channel.sampler];
    if (sampler.times.empty() || sampler.components > 4) continue;  // the builder gives every such sampler keys
    std::array<float, 4> value{};
    sampleInto(sampler, time, channel.path, value.data());
    storePointerValue(channel, value.data(), pose.materials, pose.lights, pose.cameras);
  }
}

double animationFrameTime(const Animation& animation, int frame, int frames) {
  const double start = animation.start, end = animation.end;
  if (frames <= 1) return start;
  if (frame == frames - 1) return end;  // exactly, whatever the rounding
  return start + (end - start) * frame / (frames - 1);
}

std::vector<int> animatedNodes(const Animation& animation) {
  std::vector<int> nodes;
  for (const AnimationChannel& channel : animation.channels)
    if (channel.node >= 0) nodes.push_back(channel.node);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace quatview
