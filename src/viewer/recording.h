#pragma once
// The JSON form of input recordings, for `quatview view --record` and `--replay`:
//   {"quatview_events": 1, "window": [w, h], "frames": N, "events": [{"frame": 0, "type": "key", ...}, ...]}
// - "window" (required): the size the session started with, 1-16384 each.
// - "frames" (optional; --record always writes it): the number of frames the session drew, its length.
//   Without it the length is implied by the last event's frame. At most kMaxRecordingFrames.
// - "events" (required): each event's "frame" is the frame before which it was handled: an integer,
//   not negative, never less than the previous event's (several events share a frame: they were
//   handled together, in file order), and at most the length. Events with the same frame are replayed
//   before the same drawn frame; frames in which nothing happened are not drawn again, so a replay
//   takes time in proportion to its events however large its frame numbers, and it ends after the
//   frame of its last event.
// - Budgets, checked before anything is allocated for them: a regular file (a FIFO or a device is
//   refused, never opened) of at most kMaxRecordingFileBytes, at most kMaxRecordingEvents events.
// Anything else is an InputError naming the place, such as "events[12].frame".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "viewer/input_event.h"

namespace quatview {

inline constexpr std::uint64_t kMaxRecordingFileBytes = std::uint64_t{256} << 20;
inline constexpr std::size_t kMaxRecordingEvents = std::size_t{1} << 21;
// 2^53: every frame number is then exact in any JSON reader (a double); at 60 Hz, millions of years.
inline constexpr std::uint64_t kMaxRecordingFrames = std::uint64_t{1} << 53;

// Writes `recording` as JSON, through an AtomicFile (a failure leaves the previous file as it was), with
// "frames" = `frames` (default: the last event's frame). Throws InputError when the target cannot be one
// (a directory, a missing folder), SystemError when the write fails.
void writeRecording(const std::string& path, const InputRecording& recording,
                    std::optional<std::uint64_t> frames = std::nullopt);
// Reads a recording; throws InputError naming `events[i].field` for anything malformed.
InputRecording readRecording(const std::string& path);

}  // namespace quatview
