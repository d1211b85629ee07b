// quatview animate: the file's animation sampled at times, printed per targeted node (local T, R, S,
// morph weights, world matrix) as text or JSON (docs/CLI.md gives the JSON form, kept stable).
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "commands/selector.h"
#include "core/error.h"
#include "scene/animation.h"
#include "scene/animation_pointer.h"
#include "scene/pose.h"

namespace quatview {
namespace {

using Json = nlohmann::ordered_json;

// The times asked for: --times as given, or --frames K spread over the animation.
std::vector<double> sampleTimes(const AnimateOptions& options, const Animation& animation) {
  if (!options.times.empty()) return options.times;
  if (options.frames <= 0) throw InputError("", "--times", "give --times T1,T2,... or --frames K");
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(options.frames));
  for (int k = 0; k < options.frames; ++k) times.push_back(animationFrameTime(animation, k, options.frames));
  return times;
}

template <typename Vector>
Json components(const Vector& v, int count) {
  Json array = Json::array();
  for (int i = 0; i < count; ++i) array.push_back(v[i]);
  return array;
}

Json columnMajor(const glm::mat4& m) {
  Json array = Json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) array.push_back(m[c][r]);
  return array;
}

// One targeted node at a pose, in the JSON form.
Json nodeJson(const Scene& scene, const Pose& pose, int n) {
  Json node;
  node["node"] = n;
  node["name"] = scene.nodes[n].name;
  if (const TRS* local = std::get_if<TRS>(&pose.local[n])) {
    node["translation"] = components(local->translation, 3);
    node["rotation"] = {local->rotation.w, local->rotation.x, local->rotation.y, local->rotation.z};
    node["scale"] = components(local->scale, 3);
  } else {
    node["matrix"] = columnMajor(std::get<glm::mat4>(pose.local[n]));
  }
  if (!pose.weights[n].empty()) node["weights"] = pose.weights[n];
  node["world"] = columnMajor(pose.world[n]);
  return node;
}

std::string numbers(const float* values, std::size_t count) {
  std::string text;
  char number[32];
  for (std::size_t i = 0; i < count; ++i) {
    std::snprintf(number, sizeof number, "%s%.9g", i ? ", " : "", static_cast<double>(values[i]));
    text += number;
  }
  return text;
}

// One targeted node at a pose, as text: two lines.
void printNode(const Scene& scene, const Pose& pose, int n) {
  std::cout << "  node " << n << " \"" << scene.nodes[n].name << "\": ";
  if (const TRS* local = std::get_if<TRS>(&pose.local[n])) {
    const float rotation[4] = {local->rotation.w, local->rotation.x, local->rotation.y, local->rotation.z};
    std::cout << "translation " << numbers(&local->translation.x, 3) << "; rotation (w, x, y, z) "
              << numbers(rotation, 4) << "; scale " << numbers(&local->scale.x, 3);
  } else {
    const glm::mat4& matrix = std::get<glm::mat4>(pose.local[n]);
    std::cout << "matrix (columns)";
    for (int c = 0; c < 4; ++c) std::cout << " [" << numbers(&matrix[c].x, 4) << "]";
  }
  if (!pose.weights[n].empty()) std::cout << "; weights " << numbers(pose.weights[n].data(), pose.weights[n].size());
  std::cout << "\n    world (columns):";
  for (int c = 0; c < 4; ++c) std::cout << " [" << numbers(&pose.world[n][c].x, 4) << "]";
  std::cout << "\n";
}

}  // namespace

int runAnimate(const AnimateOptions& options) {
  const LoadedScene loaded = loadModelWithWarnings(options.model, options.load);
  const Scene& scene = loaded.scene;
  if (scene.animations.empty()) throw InputError(options.model, "animations", "the file has no animations");
  const int index = options.animation.empty() ? 0
                                              : resolveSelector(options.model, "--animation", options.animation,
                                                                namesOf(scene.animations), "animation");
  const Animation& animation = scene.animations[index];
  const std::vector<double> times = sampleTimes(options, animation);
  const std::vector<int> nodes = animatedNodes(animation);
  std::vector<const AnimationChannel*> pointers;  // KHR_animation_pointer channels, in the file's order
  for (const AnimationChannel& channel : animation.channels)
    if (!channel.pointer.empty()) pointers.push_back(&channel);

  Pose pose;
  if (options.json) {
    Json samples = Json::array();
    for (double time : times) {
      poseAt(scene, index, time, pose);
      Json sample;
      sample["time"] = time;
      sample["nodes"] = Json::array();
      for (int n : nodes)
        if (static_cast<std::size_t>(n) < scene.nodes.size()) sample["nodes"].push_back(nodeJson(scene, pose, n));
      if (!pointers.empty()) {
        sample["pointers"] = Json::array();
        for (const AnimationChannel* channel : pointers)
          sample["pointers"].push_back({{"pointer", channel->pointer}, {"value", pointerValue(scene, pose, *channel)}});
      }
      samples.push_back(std::move(sample));
    }
    Json out;
    out["animation"] = {{"index", index}, {"name", animation.name}, {"duration", animation.duration()}};
    out["samples"] = std::move(samples);
    std::cout << out.dump(2, ' ', false, Json::error_handler_t::replace) << "\n";
    return kExitOk;
  }
  const float range[3] = {animation.start, animation.end, animation.duration()};
  std::cout << "animation " << index << " \"" << animation.name << "\": from, to, duration (s) " << numbers(range, 3)
            << "; " << animation.channels.size() << " channels on " << nodes.size() << " nodes\n";
  char line[48];
  for (double time : times) {
    poseAt(scene, index, time, pose);
    std::snprintf(line, sizeof line, "time %.17g\n", time);
    std::cout << line;
    for (int n : nodes)
      if (static_cast<std::size_t>(n) < scene.nodes.size()) printNode(scene, pose, n);
    for (const AnimationChannel* channel : pointers) {
      const std::vector<float> value = pointerValue(scene, pose, *channel);
      std::cout << "  pointer " << channel->pointer << ": " << numbers(value.data(), value.size()) << "\n";
    }
  }
  return kExitOk;
}

}  // namespace quatview
