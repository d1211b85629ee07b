#pragma once
// What the renderer was last given of the file's animation: the framing of the animation playing
// (fixed while it plays, so neither its motion nor a rotation moves the camera) and the pose at the
// viewer's time, each recomputed only when it changed.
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
  void apply(Renderer& renderer, const Scene& scene, const FileAnimation& animation);

 private:
  // Sampling a whole animation takes a while on a large model: each animation's framing once.
  const Framing& framingOf(const Scene& scene, int animation);

  std::vector<std::optional<Framing>> framings_;
  int framed_ = -1, posed_ = -1;  // the renderer starts at the rest framing and pose (setScene)
  double time_ = 0;
  Pose pose_;
};

}  // namespace quatview
