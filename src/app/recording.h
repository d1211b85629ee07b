#pragma once
// The JSON form of input recordings, for `quatview view --record` and `--replay`.
#include <string>

#include "host/input_event.h"

namespace quatview {

// Writes `recording` as JSON. Throws SystemError when the file cannot be written.
void writeRecording(const std::string& path, const InputRecording& recording);
// Reads a recording; throws InputError naming `events[i].field` for anything malformed.
InputRecording readRecording(const std::string& path);

}  // namespace quatview
