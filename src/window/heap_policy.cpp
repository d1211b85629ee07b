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

}  // namespace quatview
