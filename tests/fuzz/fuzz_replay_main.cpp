// A main for a fuzz harness in the normal build (gcc, no libFuzzer): runs LLVMFuzzerTestOneInput on each
// file named on the command line, so every regression input is a CTest test (tests/fuzz/regressions.cmake).
// A harness aborts on anything but the expected error, which fails the test.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 2;
    }
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    std::printf("ok: %s (%zu bytes)\n", argv[i], bytes.size());
  }
  return 0;
}
