// window/heap_policy: with mapLargeBlocks() a big block freed goes back to the system even when a
// small block was allocated after it; with glibc's default (the twin) it stays in the heap. The pages
// of small blocks freed below a live one leave the resident set when returnFreePages() trims (the
// twin: not without it). Each case runs in a child process of its own (EXPECT_EXIT), since the
// allocator's thresholds and the resident set are per process.
#include "window/heap_policy.h"

#include <gtest/gtest.h>
#include <malloc.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <vector>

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

std::size_t residentBytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

// What a burst of input leaves: 64 MiB of 64 KiB blocks (llvmpipe's binning blocks) and small ones
// freed, one live block above them. Exits 0 when at least 48 MiB left the resident set, 1 when they stayed.
[[noreturn]] void freeBlocksAndExit(bool trim) {
  constexpr std::size_t kMiB = std::size_t{1024} * 1024;
  std::vector<void*> blocks;
  for (std::size_t total = 0; total < 64 * kMiB;) {
    const std::size_t size = blocks.size() % 2 ? 64 * 1024 : 1024;
    blocks.push_back(std::malloc(size));
    std::memset(blocks.back(), 1, size);
    total += size;
  }
  void* top = std::malloc(1024);  // keeps the heap's top: glibc alone gives back only a free top
  std::memset(top, 1, 1024);
  sink = top;
  const std::size_t before = residentBytes();
  for (void* b : blocks) std::free(b);
  if (trim && !returnFreePages()) std::_Exit(2);
  const std::size_t after = residentBytes();
  std::_Exit(before > after && before - after >= 48 * kMiB ? 0 : 1);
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

TEST(HeapPolicy, FreePagesBelowALiveBlockLeaveWhenTrimmed) {
  if (!kGlibcAllocator) GTEST_SKIP() << "a sanitizer's allocator, not glibc's";
  EXPECT_EXIT((mapLargeBlocks(), freeBlocksAndExit(true)), ::testing::ExitedWithCode(0), "");
}

TEST(HeapPolicy, WithoutTheTrimTheyStay) {  // the twin
  if (!kGlibcAllocator) GTEST_SKIP() << "a sanitizer's allocator, not glibc's";
  EXPECT_EXIT((mapLargeBlocks(), freeBlocksAndExit(false)), ::testing::ExitedWithCode(1), "");
}

TEST(IdleTrim, TrimsWhenIdleAfterDrawingAtMostOncePerInterval) {
  IdleTrim trim;
  const IdleTrim::Clock::time_point t0{std::chrono::seconds(100)};
  EXPECT_TRUE(trim.idle(t0));                              // the load's temporaries, once the window is up
  EXPECT_FALSE(trim.idle(t0 + IdleTrim::kInterval * 10));  // nothing drawn since: nothing to give back
  trim.drawn();
  EXPECT_FALSE(trim.idle(t0 + IdleTrim::kInterval / 2));  // a held key's repeats: not every frame
  EXPECT_TRUE(trim.idle(t0 + IdleTrim::kInterval));       // the skipped one, at the next idle once the time has come
  trim.drawn();
  EXPECT_FALSE(trim.idle(t0 + IdleTrim::kInterval + IdleTrim::kInterval / 2));
  EXPECT_TRUE(trim.idle(t0 + IdleTrim::kInterval * 3));
}

}  // namespace
}  // namespace quatview
