#include "window/pose_sync.h"

#include "scene/node_visibility.h"

namespace quatview {

void PoseSync::apply(Renderer& renderer, const Scene& scene, const FileAnimation& animation, int framedNode) {
  if (animation.index != framed_ || framedNode != framedNode_) {
    // A part is framed as `render --frame-node` frames it: its vertices at the pose of this moment.
    const Framing part = framedNode >= 0 ? poseFraming(scene, poseAt(scene, animation.index, animation.playhead.time),
                                                       subtreeNodes(scene, framedNode))
                                         : Framing{};
    renderer.setFraming(!part.bounds.empty()   ? part
                        : animation.index >= 0 ? framingOf(scene, animation.index)
                                               : scene.framing);
    framed_ = animation.index;
    framedNode_ = framedNode;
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
