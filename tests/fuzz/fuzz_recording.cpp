// libFuzzer harness for quatview::readRecording (src/viewer/recording.cpp; see README.md here).
// Expected: InputError for a bad file. A recording that reads has frames that never decrease and
// writes and reads back to the same events.
#include <string>

#include "core/error.h"
#include "fuzz_input.h"
#include "viewer/recording.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatview;
  using namespace quatview_fuzz;
  FuzzInput input("events.json", data, size);
  try {
    const InputRecording recording = readRecording(input.path());
    for (std::size_t i = 1; i < recording.events.size(); ++i)
      if (recording.events[i].frame < recording.events[i - 1].frame) broken("fuzz_recording", "frames decrease");
    const std::string copy = input.sibling("copy.json");
    writeRecording(copy, recording);
    const InputRecording back = readRecording(copy);
    if (back.events.size() != recording.events.size() || back.width != recording.width)
      broken("fuzz_recording", "the written recording reads back different");
    for (std::size_t i = 0; i < back.events.size(); ++i)
      if (back.events[i].frame != recording.events[i].frame || back.events[i].type != recording.events[i].type ||
          back.events[i].paths != recording.events[i].paths)
        broken("fuzz_recording", "event " + std::to_string(i) + " reads back different");
  } catch (const InputError& e) {
    if (verbose()) std::fprintf(stderr, "InputError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_recording", &e);
  } catch (...) {
    unexpected("fuzz_recording", nullptr);
  }
  return 0;
}
