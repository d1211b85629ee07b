// Benchmark: the cost per frame of sampling 1,000 animation channels (applyAnimation) and of the whole
// pose (poseAt: rest transforms, sampling, world matrices, weights), in the viewer's steady state (one
// Pose reused). Not a test: it prints figures for docs/PERFORMANCE.md.
//   cmake --build build --target animation_sampling_bench && build/tests/animation/animation_sampling_bench [FRAMES]
#include <ctime>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "scene/animation.h"
#include "scene/pose.h"

namespace {

using quatview::Animation;
using quatview::AnimationChannel;
using quatview::AnimationPath;
using quatview::AnimationSampler;
using quatview::SamplerInterpolation;

constexpr int kNodes = 334;  // x 3 paths = 1,002 channels
constexpr int kKeys = 60;    // 2 s at 30 keys a second

// A scene of kNodes nodes in chains of 10, each with translation, rotation and scale channels, the
// modes in turn, kKeys keys each at 1/30 s.
quatview::Scene benchScene() {
  quatview::Scene scene;
  scene.nodes.resize(kNodes);
  for (int i = 0; i < kNodes; ++i) {
    if (i % 10) {
      scene.nodes[i].parent = i - 1;
      scene.nodes[i - 1].children.push_back(i);
    } else {
      scene.roots.push_back(i);
    }
    scene.traversal.push_back(i);
  }
  Animation animation;
  animation.name = "bench";
  const SamplerInterpolation modes[] = {SamplerInterpolation::Linear, SamplerInterpolation::CubicSpline,
                                        SamplerInterpolation::Step};
  for (int i = 0; i < kNodes; ++i)
    for (AnimationPath path : {AnimationPath::Translation, AnimationPath::Rotation, AnimationPath::Scale}) {
      AnimationSampler sampler;
      sampler.interpolation = modes[(i + static_cast<int>(path)) % 3];
      sampler.components = path == AnimationPath::Rotation ? 4 : 3;
      const int perKey = sampler.interpolation == SamplerInterpolation::CubicSpline ? 3 : 1;
      for (int k = 0; k < kKeys; ++k) {
        sampler.times.push_back(static_cast<float>(k) / 30.0f);
        for (int e = 0; e < perKey; ++e) {
          const float a = 0.1f * static_cast<float>(k + i);
          if (path == AnimationPath::Rotation) {  // unit x, y, z, w
            const float h = 0.5f * a;
            sampler.values.insert(sampler.values.end(), {std::sin(h) * 0.6f, std::sin(h) * 0.8f, 0.0f, std::cos(h)});
          } else {
            sampler.values.insert(sampler.values.end(), {std::sin(a), std::cos(a), 1.0f + 0.1f * std::sin(3 * a)});
          }
        }
      }
      AnimationChannel channel;
      channel.node = i;
      channel.path = path;
      channel.sampler = static_cast<int>(animation.samplers.size());
      animation.channels.push_back(channel);
      animation.samplers.push_back(std::move(sampler));
    }
  animation.start = 0.0f;
  animation.end = static_cast<float>(kKeys - 1) / 30.0f;
  scene.animations.push_back(std::move(animation));
  return scene;
}

// This thread's CPU time in ns: on a shared machine (other builds running) wall time measures the
// queue for a core, not the work.
double threadCpuNs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e9 + static_cast<double>(t.tv_nsec);
}

// Median of `runs` timings (CPU ns per frame) of `frame(time)` over `frames` frames across the animation.
template <typename Frame>
double medianNsPerFrame(int frames, int runs, double duration, Frame&& frame) {
  std::vector<double> perFrame;
  for (int run = 0; run < runs; ++run) {
    const double begin = threadCpuNs();
    for (int f = 0; f < frames; ++f) frame(duration * f / frames);
    perFrame.push_back((threadCpuNs() - begin) / frames);
  }
  std::sort(perFrame.begin(), perFrame.end());
  return perFrame[perFrame.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 2000;
  const quatview::Scene scene = benchScene();
  const Animation& animation = scene.animations[0];
  quatview::Pose pose;
  quatview::poseAt(scene, 0, 0.0, pose);  // the first call allocates; the timed ones reuse
  const double duration = animation.duration();
  float checksum = 0.0f;  // keeps the work observable
  const double sampling = medianNsPerFrame(frames, 7, duration, [&](double t) {
    quatview::applyAnimation(animation, t, pose.local, pose.weights);
    if (const auto* trs = std::get_if<quatview::TRS>(&pose.local[kNodes - 1])) checksum += trs->translation.x;
  });
  const double whole = medianNsPerFrame(frames, 7, duration, [&](double t) {
    quatview::poseAt(scene, 0, t, pose);
    checksum += pose.world[kNodes - 1][3][0];
  });
  std::printf("channels: %zu (%d nodes, %d keys each; LINEAR, CUBICSPLINE and STEP in turn)\n",
              animation.channels.size(), kNodes, kKeys);
  std::printf("frames: %d, median of 7 runs, thread CPU time\n", frames);
  std::printf("sampling (applyAnimation): %.1f us a frame (goal: under 100)\n", sampling / 1000.0);
  std::printf("whole pose (poseAt: rest, sampling, world matrices): %.1f us a frame\n", whole / 1000.0);
  std::printf("checksum %g\n", static_cast<double>(checksum));
  return 0;
}
