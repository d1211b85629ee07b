// Preloaded into the window by window.idle_trim: every malloc_trim call appends its time (seconds on
// CLOCK_MONOTONIC, the clock of std::chrono::steady_clock) to the file $QUATVIEW_TRIM_LOG, then trims.
#include <dlfcn.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <ctime>

extern "C" __attribute__((visibility("default"))) int malloc_trim(std::size_t pad) {
  using Trim = int (*)(std::size_t);
  static const auto real = reinterpret_cast<Trim>(dlsym(RTLD_NEXT, "malloc_trim"));
  if (const char* path = std::getenv("QUATVIEW_TRIM_LOG")) {
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (std::FILE* log = std::fopen(path, "a")) {
      std::fprintf(log, "%lld.%09ld\n", static_cast<long long>(now.tv_sec), now.tv_nsec);
      std::fclose(log);
    }
  }
  return real ? real(pad) : 0;
}
