#pragma once
// Keyframe files (JSON), for `quatview render --keyframes` and the viewer's Ctrl+S:
//   {"interpolation": "slerp", "loop": false,
//    "keyframes": [{"time": 0, "orientation": [1, 0, 0, 0]}, {"time": 2, "axis_angle": [0, 0, 1, 90]}]}
// - "keyframes" (required): at least one key; each key is an object with "time" (seconds, finite,
//   strictly greater than the previous key's; negative is fine) and exactly one of "orientation"
//   [w, x, y, z] (scalar first; any non-zero finite scale: one whose norm is not 1 within
//   kKeyUnitNormTolerance is normalised, with a warning) or "axis_angle" [x, y, z, degrees] (non-zero axis,
//   right-handed).
// - "interpolation" (optional): "slerp" (default) or "squad"; "loop" (optional): true or false (default).
// - Anything else (an unknown field, a missing or mistyped value, a number that is not finite such as
//   1e999, a zero quaternion) is an InputError whose `where` names the key and field, such as
//   "keyframes[1].time" or "keyframes[0].orientation[2]".
// - Budgets, checked before anything is allocated for them: the file is read only if it is a regular file
//   (a FIFO or a device is refused, never opened) of at most kMaxKeyframeFileBytes, with at most
//   kMaxKeyframes keys; JSON nested at most kMaxJsonDepth levels. Reading takes time linear in the size.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/keyframes.h"

namespace quatview {

inline constexpr std::uint64_t kMaxKeyframeFileBytes = std::uint64_t{128} << 20;
inline constexpr std::size_t kMaxKeyframes = std::size_t{1} << 20;

// Reads a keyframe file. Throws InputError(path, where, reason) for anything malformed (exit 2);
// appends to `warnings` one line per non-unit orientation, "keyframes[i].orientation: ...", without
// the path (the caller prints it).
KeyframeTrack readKeyframes(const std::string& path, std::vector<std::string>& warnings);

// Writes `track` in the form above: interpolation, loop, and every key as time (seconds, exact double)
// and orientation [w, x, y, z] (each float in the fewest digits, at most %.9g, that read back to the
// same float), so readKeyframes gives back the same track bit for bit. Written through an AtomicFile
// (core/files.h): complete or not at all, a failure leaves the previous file as it was. Throws
// InputError when the target cannot be one (its folder is missing, it is a directory or a FIFO),
// SystemError when the write fails, std::invalid_argument for an empty track (a file needs a key).
void writeKeyframes(const std::string& path, const KeyframeTrack& track);

}  // namespace quatview
