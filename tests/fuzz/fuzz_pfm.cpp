// libFuzzer harness for quatview::readPfm (src/image/pfm.cpp; see README.md here): each input is
// a file on tmpfs. Expected: ImageError for a bad file.
#include <string>

#include "fuzz_input.h"
#include "image/pfm.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatview;
  using namespace quatview_fuzz;
  FuzzInput input("image.pfm", data, size);
  try {
    const FloatImage image = readPfm(input.path());
    if (image.data.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                                 static_cast<std::size_t>(image.channels))
      broken("fuzz_pfm", "readPfm: the buffer does not match the size");
  } catch (const ImageError& e) {
    if (verbose()) std::fprintf(stderr, "ImageError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_pfm", &e);
  } catch (...) {
    unexpected("fuzz_pfm", nullptr);
  }
  return 0;
}
