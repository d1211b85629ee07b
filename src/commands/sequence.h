#pragma once
// What each frame of a `quatview render` sequence shows, and where it goes.
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "cli/options.h"
#include "core/keyframes.h"

namespace quatview {

// The orientation of every frame, k = 0 .. N-1:
// --keyframes with --frames N: the track sampled at N times evenly spaced from the first to the last
//   key time, both included (N = 1: the first key time);
// --turntable N: a turn of 360 k / N degrees about the view-space axis, after the orientation flags
//   (so frame N would repeat frame 0, and is not rendered);
// otherwise `count` copies of the single orientation of the flags (an animation plays, the view stays).
std::vector<glm::quat> sequenceOrientations(const RenderOptions& options, const KeyframeTrack* track, int count);

// The file's animation time of every frame, k = 0 .. count-1: --fps F: start + k / F; otherwise count
// times evenly spaced from start to end, both included (scene/animation.h: animationFrameTime), also
// with --turntable or --keyframes (the view turns while the file plays).
std::vector<double> sequenceTimes(const RenderOptions& options, const Animation& animation, int count);

}  // namespace quatview
