#include "window/heap_policy.h"

#include <malloc.h>

namespace quatview {

bool mapLargeBlocks() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;  // the sanitizer's allocator ignores mallopt
#else
  // Setting M_MMAP_THRESHOLD also turns off glibc's dynamic raising of it (and of the trim threshold).
  return mallopt(M_MMAP_THRESHOLD, kMappedBlockBytes) == 1;
#endif
}

bool returnFreePages() {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  return false;  // the sanitizer's allocator keeps its own pages
#else
  return malloc_trim(0) == 1;
#endif
}

bool IdleTrim::idle(Clock::time_point now) {
  if (!pending_ || (last_ && now < *last_ + kInterval)) return false;
  returnFreePages();
  pending_ = false;
  last_ = now;
  return true;
}

}  // namespace quatview
