#include "window/pose_sync.h"

namespace quatview {

void PoseSync::apply(Renderer& renderer, const Scene& scene, const FileAnimation& animation) {
  if (animation.index != framed_) {
    renderer.setFraming(animation.index >= 0 ? framingOf(scene, animation.index) : scene.framing);
    framed_ = animation.index;
  }
  const double time = animation.playhead.time;
  if (animation.index != posed_ || time != time_) {
    poseAt(scene, animation.index, time, pose_);
    renderer.setPose(pose_);
    posed_ = animation.index;
    time_ = time;
  }
}

const Framing& PoseSync::framingOf(const Scene& scene, int animation) {
  framings_.resize(scene.animations.size());
  std::optional<Framing>& framing = framings_[static_cast<std::size_t>(animation)];
  if (!framing) framing = animationFraming(scene, animation);
  return *framing;
}

}  // namespace quatview
