// libFuzzer harness for quatview::readPng and readPngFloat (src/image/; see README.md here). They take
// a path (there is no memory entry point), so each input is a file on tmpfs. Expected: ImageError for
// a bad file; a file that reads gives an image whose buffer matches its size.
#include <string>

#include "fuzz_input.h"
#include "image/png.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quatview;
  using namespace quatview_fuzz;
  FuzzInput input("image.png", data, size);
  try {
    const Image image = readPng(input.path());
    if (image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
      broken("fuzz_png", "readPng: the buffer does not match the size");
  } catch (const ImageError& e) {
    if (verbose()) std::fprintf(stderr, "readPng ImageError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_png (readPng)", &e);
  } catch (...) {
    unexpected("fuzz_png (readPng)", nullptr);
  }
  try {
    const FloatImage image = readPngFloat(input.path());
    if (image.data.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                                 static_cast<std::size_t>(image.channels))
      broken("fuzz_png", "readPngFloat: the buffer does not match the size");
  } catch (const ImageError& e) {
    if (verbose()) std::fprintf(stderr, "readPngFloat ImageError: %s\n", e.what());
  } catch (const std::exception& e) {
    unexpected("fuzz_png (readPngFloat)", &e);
  } catch (...) {
    unexpected("fuzz_png (readPngFloat)", nullptr);
  }
  return 0;
}
