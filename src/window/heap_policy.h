#pragma once
// How the window's process asks glibc for big blocks. Internal to the window.

namespace quatview {

// Every block of kMappedBlockBytes or more is its own mapping, given back to the system when freed.
// glibc's default raises that threshold to the largest block freed so far (up to 32 MiB): after the
// first resize the framebuffers Mesa allocates for each new window size come from the heap, where
// what a resize frees stays resident behind later small blocks, so the window grew by tens of MiB over
// a ten-minute soak of resizes (docs/PERFORMANCE.md, "Soak"). Pinning the threshold keeps it flat.
// Returns false where the allocator is not glibc's (a sanitizer's), which then decides alone.
inline constexpr int kMappedBlockBytes = 128 * 1024;  // glibc's own starting threshold
bool mapLargeBlocks();

}  // namespace quatview
