#pragma once
// How the window's process asks glibc for memory and gives it back. Internal to the window.
#include <chrono>
#include <optional>

namespace quatview {

// Every block of kMappedBlockBytes or more is its own mapping, given back to the system when freed.
// glibc's default raises that threshold to the largest block freed so far (up to 32 MiB): after the
// first resize the framebuffers Mesa allocates for each new window size come from the heap, where
// what a resize frees stays resident behind later small blocks, so the window grew by tens of MiB over
// a ten-minute soak of resizes (docs/PERFORMANCE.md, "Soak"). Pinning the threshold keeps it flat.
// Returns false where the allocator is not glibc's (a sanitizer's), which then decides alone.
inline constexpr int kMappedBlockBytes = 128 * 1024;  // glibc's own starting threshold
bool mapLargeBlocks();

// Gives the free pages inside the heap back to the system (malloc_trim). glibc returns by itself only
// a free stretch at the heap's top; the pages of the blocks a frame frees below a block still in use
// (llvmpipe's 64 KiB binning blocks, a shader compile's) stay resident, so the idle window kept the
// peak of every burst of input. Returns whether pages were given back.
bool returnFreePages();

// The window gives its free pages back when it goes idle after drawing: the frames' temporaries are
// freed by then. At most once per kInterval, so that a held key's repeats (idle between frames) do not
// trim, and fault the same pages in again, every frame; a trim skipped waits for the next time the
// window goes idle (no timer: an idle window waits for input and nothing else).
class IdleTrim {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kInterval{500};
  void drawn() { pending_ = true; }  // a frame (or the model's load) since the last trim
  bool idle(Clock::time_point now);  // the window goes idle: trims when due; returns whether it did

 private:
  bool pending_ = true;  // the load's temporaries
  std::optional<Clock::time_point> last_;
};

}  // namespace quatview
