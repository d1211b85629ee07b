#include "app/sequence.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "core/rotation.h"

namespace quatview {

std::vector<glm::quat> sequenceOrientations(const RenderOptions& options, const KeyframeTrack* track) {
  std::vector<glm::quat> orientations;
  if (track) {
    // From the first key to the last, both included: the loop flag is for playback, not for this.
    KeyframeTrack once = *track;
    once.setLoop(false);
    const int n = options.frames;
    for (int k = 0; k < n; ++k) {
      // t_k computed from k alone (no accumulated sum), so the last frame is exactly the last key time.
      const double t =
          n == 1 ? track->startTime() : track->startTime() + track->duration() * static_cast<double>(k) / (n - 1);
      orientations.push_back(once.sample(k == n - 1 && n > 1 ? track->endTime() : t));
    }
  } else if (options.turntable > 0) {
    const int n = options.turntable;
    for (int k = 0; k < n; ++k) {
      const float angle = static_cast<float>(2.0 * M_PI * k / n);
      orientations.push_back(
          glm::normalize(rotationFromAxisAngle(options.turntableAxis, angle) * options.view.orientation));
    }
  } else {
    orientations.push_back(options.view.orientation);
  }
  return orientations;
}

int sequenceFrameCount(const RenderOptions& options) {
  if (!options.keyframes.empty()) return options.frames;
  return options.turntable;
}

std::string framePath(const std::string& pattern, int k) {
  const int size = std::snprintf(nullptr, 0, pattern.c_str(), k);
  std::vector<char> text(static_cast<std::size_t>(size) + 1);
  std::snprintf(text.data(), text.size(), pattern.c_str(), k);
  return text.data();
}

}  // namespace quatview
