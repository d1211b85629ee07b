// libFuzzer harness for quatview::readKeyframes (src/core/keyframe_file.cpp; see README.md here).
// Expected: InputError for a bad file. A file that reads must also write and read back to the same
// track, bit for bit (writeKeyframes' promise), and sample to unit quaternions.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/keyframe_file.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatview;
  using namespace quatview_fuzz;
  FuzzInput input("keys.json", data, size);
  try {
    std::vector<std::string> warnings;
    const KeyframeTrack track = readKeyframes(input.path(), warnings);
    const std::string copy = input.sibling("copy.json");
    writeKeyframes(copy, track);
    std::vector<std::string> none;
    const KeyframeTrack back = readKeyframes(copy, none);
    if (back.size() != track.size() || back.interpolation() != track.interpolation() || back.loops() != track.loops())
      broken("fuzz_keyframes", "the written track reads back different");
    const auto sameBits = [](const glm::quat& a, const glm::quat& b) {
      for (int c = 0; c < 4; ++c) {
        std::uint32_t x = 0, y = 0;
        std::memcpy(&x, &a[c], sizeof x);
        std::memcpy(&y, &b[c], sizeof y);
        if (x != y) return false;
      }
      return true;
    };
    for (std::size_t i = 0; i < track.size(); ++i)
      if (back.keys()[i].time != track.keys()[i].time ||
          !sameBits(back.keys()[i].orientation, track.keys()[i].orientation))
        broken("fuzz_keyframes", "key " + std::to_string(i) + " reads back different");
    for (const double t : {track.startTime(), track.endTime(), 0.5 * (track.startTime() + track.endTime())}) {
      if (!std::isfinite(t)) continue;
      const glm::quat q = track.sample(t);
      const float norm = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
      if (!(std::fabs(norm - 1.0f) < 1e-3f)) broken("fuzz_keyframes", "a sample is not a unit quaternion");
    }
  } catch (const InputError& e) {
    if (verbose()) std::fprintf(stderr, "InputError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_keyframes", &e);
  } catch (...) {
    unexpected("fuzz_keyframes", nullptr);
  }
  return 0;
}
