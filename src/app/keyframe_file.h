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
#include <string>
#include <vector>

#include "core/keyframes.h"

namespace quatview {

// Reads a keyframe file. Throws InputError(path, where, reason) for anything malformed (exit 2);
// appends to `warnings` one line per non-unit orientation, "keyframes[i].orientation: ...", without
// the path (the caller prints it).
KeyframeTrack readKeyframes(const std::string& path, std::vector<std::string>& warnings);

// Writes `track` in the form above: interpolation, loop, and every key as time (seconds, exact double)
// and orientation [w, x, y, z] (each float in the fewest digits, at most %.9g, that read back to the
// same float), so readKeyframes gives back the same track bit for bit. Throws SystemError when the file
// cannot be written, std::invalid_argument for an empty track (a file needs at least one key).
void writeKeyframes(const std::string& path, const KeyframeTrack& track);

}  // namespace quatview
