// libFuzzer harness for quatview::readPng, readPngFloat and decodePngRgba8 (src/image/png.h; see
// README.md here). The first two take a path, so each input is a file on tmpfs. Expected: ImageError for
// a bad file; a file that reads gives an image whose buffer matches its size; the textures' decode from
// memory gives readPng's pixels whenever readPng reads the file (one reader), and refuses nothing it reads.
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
    Image fromMemory;
    try {
      decodePngRgba8(data, size, kDefaultMaxImageBytes, fromMemory.width, fromMemory.height, fromMemory.rgba);
    } catch (const ImageError& e) {
      broken("fuzz_png", std::string("decodePngRgba8 refused what readPng read: ") + e.what());
    }
    if (fromMemory.width != image.width || fromMemory.height != image.height || fromMemory.rgba != image.rgba)
      broken("fuzz_png", "decodePngRgba8 and readPng decoded different pixels");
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
