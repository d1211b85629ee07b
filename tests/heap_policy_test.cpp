// window/heap_policy: with mapLargeBlocks() a big block freed goes back to the system even when a
// small block was allocated after it; with glibc's default (the twin) it stays in the heap. Each case
// runs in a child process of its own (EXPECT_EXIT), since the allocator's thresholds are per process.
#include "window/heap_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

namespace quatview {
namespace {

void* volatile sink;  // the blocks are used, so the compiler keeps every malloc and free

// A window resize as Mesa allocates it: a framebuffer freed, one of another size, a small block after it,
// the second framebuffer freed. Exits 0 when the heap then holds under 4 MiB free, 1 when it kept it.
[[noreturn]] void resizeAndExit(bool policy) {
  if (policy && !mapLargeBlocks()) std::_Exit(2);
  constexpr std::size_t kMiB = std::size_t{1024} * 1024;
  void* first = std::malloc(25 * kMiB);  // 1600x1000, 4 samples of RGBA8
  std::memset(first, 1, 25 * kMiB);
  sink = first;
  std::free(first);  // glibc's default raises its mmap threshold to 25 MiB here
  void* second = std::malloc(20 * kMiB);
  std::memset(second, 1, 20 * kMiB);
  sink = second;
  void* small = std::malloc(4096);  // above `second` in the heap when it came from there
  std::memset(small, 1, 4096);
  sink = small;
  std::free(second);
  const struct mallinfo2 heap = mallinfo2();
  std::_Exit(heap.fordblks < 4 * kMiB ? 0 : 1);
}

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kGlibcAllocator = false;
#else
constexpr bool kGlibcAllocator = true;
#endif

TEST(HeapPolicy, AFreedFramebufferLeavesTheHeap) {
  if (!kGlibcAllocator) GTEST_SKIP() << "a sanitizer's allocator, not glibc's";
  EXPECT_EXIT(resizeAndExit(true), ::testing::ExitedWithCode(0), "");
}

TEST(HeapPolicy, GlibcsDefaultKeepsIt) {  // the twin: without the policy the 20 MiB stay in the heap
  if (!kGlibcAllocator) GTEST_SKIP() << "a sanitizer's allocator, not glibc's";
  EXPECT_EXIT(resizeAndExit(false), ::testing::ExitedWithCode(1), "");
}

}  // namespace
}  // namespace quatview
