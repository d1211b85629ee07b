#pragma once
// What the renderer was last given of the file's animation: the framing of the animation playing
// (fixed while it plays, so neither its motion nor a rotation moves the camera) and the pose at the
// viewer's time, each recomputed only when it changed; or, when the outline framed a part, that part's
// framing at the time it was framed.
#include <optional>
#include <vector>

#include "core/framing.h"
#include "render/renderer.h"
#include "scene/pose.h"
#include "scene/scene.h"
#include "viewer/viewer.h"

namespace quatview {

class PoseSync {
 public:
  void reset() { *this = PoseSync{}; }  // a new scene: the renderer is back at its rest pose and framing
  // `framedNode`: the node whose subtree the view is fitted to (ViewerController::framedNode), -1 the model.
  void apply(Renderer& renderer, const Scene& scene, const FileAnimation& animation, int framedNode = -1);

 private:
  // Sampling a whole animation takes a while on a large model: each animation's framing once.
  const Framing& framingOf(const Scene& scene, int animation);

  std::vector<std::optional<Framing>> framings_;
  int framed_ = -1, posed_ = -1;
  int framedNode_ = -1;  // the renderer starts at the rest framing and pose (setScene)
  double time_ = 0;
  Pose pose_;
};

}  // namespace quatview
