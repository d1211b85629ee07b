// Fuzz build only (QUATVIEW_FUZZ_TINYGLTF_FROM_SOURCE): tinygltf's and stb_image's implementations,
// compiled from the system headers (libtinygltf-dev, libstb-dev) so that the fuzzer's coverage
// instrumentation and the sanitizers see inside them. Debian's libtinygltf.so and libstb.so are
// built from the same headers; these definitions take precedence over theirs when linked into the
// fuzzer executable.
#define TINYGLTF_IMPLEMENTATION
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <tiny_gltf.h>
