// Preloaded into quatview's window by `bench/soak.py --without-trim`: malloc_trim does nothing, so the
// same binary runs without window/heap_policy.h's idle trim and a soak measures what the trim is worth.
#include <cstddef>

extern "C" __attribute__((visibility("default"))) int malloc_trim(std::size_t /*pad*/) { return 0; }
