// Animations: channels (node paths and KHR_animation_pointer targets) and their samplers' key times and
// values.
#include <algorithm>
#include <cmath>

#include "gltf/gltf_builder.h"
#include "scene/animation_pointer.h"

namespace quatview {
namespace {

bool pointerChannel(const tinygltf::AnimationChannel& source, AnimationChannel& channel) {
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

}  // namespace

void buildAnimations(BuildContext& ctx, Scene& scene) {
  for (int a = 0; a < static_cast<int>(ctx.model.animations.size()); ++a) {
    const tinygltf::Animation& source = ctx.model.animations[static_cast<std::size_t>(a)];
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
        fail(ctx, at + ".sampler", "sampler index " + std::to_string(ch.sampler) + " is out of range");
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
          warn(ctx, at + ".target.path", "\"" + ch.target_path + "\" is not animated by quatview; channel ignored");
          continue;
        }
      }
      if (channel.node != -1 && (channel.node < 0 || channel.node >= static_cast<int>(scene.nodes.size())))
        fail(ctx, at + ".target.node", "node index " + std::to_string(channel.node) + " is out of range");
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
        if (mesh < 0) fail(ctx, node, "a weights channel needs a node with a mesh");
        const tinygltf::Mesh& m = ctx.model.meshes[static_cast<std::size_t>(mesh)];
        n = m.primitives.empty() ? 0 : static_cast<int>(m.primitives.front().targets.size());
        if (n == 0) fail(ctx, node, "a weights channel needs a mesh with morph targets");
      }
      const auto s = static_cast<std::size_t>(ch.sampler);
      if (components[s] != 0 && (components[s] != n || paths[s] != channel.path))
        fail(ctx, at + ".sampler", "sampler " + std::to_string(ch.sampler) + " is used for different paths");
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
        fail(ctx, at + ".interpolation", "\"" + src.interpolation + "\" is not STEP, LINEAR or CUBICSPLINE");
      sampler.components = std::max(components[s], 1);
      if (components[s] == 0) {  // unused by any channel quatview animates: kept empty
        animation.samplers.push_back(std::move(sampler));
        continue;
      }
      sampler.times = ctx.accessors.readFloats(src.input, {TINYGLTF_TYPE_SCALAR}, {TINYGLTF_COMPONENT_TYPE_FLOAT},
                                               false, at + ".input");
      if (sampler.times.empty()) fail(ctx, at + ".input", "has no key times");
      std::size_t unordered = 0;  // the first key not after the one before it; 0 for none
      for (std::size_t k = 0; k < sampler.times.size(); ++k) {
        if (!std::isfinite(sampler.times[k]) || sampler.times[k] < 0)
          fail(ctx, at + ".input", "key time " + std::to_string(k) + " is not a finite number >= 0");
        if (k > 0 && !(sampler.times[k] > sampler.times[k - 1]) && unordered == 0) unordered = k;
      }
      if (unordered > 0) {
        // It cannot be sampled (glTF 3.11 needs increasing times; an accessor without a bufferView gives
        // zeros): the file is drawn, and the animation keeps its index with nothing to play.
        warn(
            ctx, at + ".input",
            "key times are not strictly increasing (key " + std::to_string(unordered) + "); " + where + " is left out");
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
      sampler.values = ctx.accessors.readFloats(src.output, {type}, types, true, at + ".output");
      const std::size_t perKey = static_cast<std::size_t>(sampler.components) *
                                 (sampler.interpolation == SamplerInterpolation::CubicSpline ? 3 : 1);
      if (sampler.values.size() != sampler.times.size() * perKey)
        fail(ctx, at + ".output",
             "has " + std::to_string(sampler.values.size()) + " values; " + std::to_string(sampler.times.size()) +
                 " keys need " + std::to_string(sampler.times.size() * perKey));
      for (float v : sampler.values)
        if (!std::isfinite(v)) fail(ctx, at + ".output", "a value is not finite");
      animation.start = first ? sampler.times.front() : std::min(animation.start, sampler.times.front());
      animation.end = first ? sampler.times.back() : std::max(animation.end, sampler.times.back());
      first = false;
      animation.samplers.push_back(std::move(sampler));
    }
    scene.animations.push_back(std::move(animation));
  }
}

}  // namespace quatview
