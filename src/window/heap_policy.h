#pragma once
// How the window's process asks glibc for big blocks and gives free memory back. Internal to the window.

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

// Gives the free pages inside the heap back to the system (malloc_trim). A resize or a shader compile
// frees many small blocks at once, and the main arena keeps the pages they stood on resident; glibc
// returns only the free stretch at the heap's top by itself. Returns whether pages were given back.
bool returnFreePages();

// The window trims once its input has been quiet for kQuietTime: never inside a burst (a drag, a
// resize, keys), once after each and after the model's load, whether the window then waits (its idle
// wait is woken at due()) or plays an animation.
class IdleTrim {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::milliseconds kQuietTime{500};
  void input(Clock::time_point now) { due_ = now + kQuietTime; }
  void tick(Clock::time_point now);  // trims when due
  std::optional<Clock::time_point> due() const { return due_; }

 private:
  std::optional<Clock::time_point> due_;
};

}  // namespace quatview
