#include "scene/png_decode.h"

#include <png.h>

namespace quatview {

std::string decodePngRgba8(const unsigned char* bytes, std::size_t size, int& width, int& height,
                           std::vector<unsigned char>& out) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&image, bytes, size)) {
    const std::string why = image.message;
    png_image_free(&image);
    return "not a PNG libpng can read: " + why;
  }
  image.format = PNG_FORMAT_RGBA;
  out.resize(static_cast<std::size_t>(PNG_IMAGE_SIZE(image)));
  if (!png_image_finish_read(&image, nullptr, out.data(), 0, nullptr)) {
    const std::string why = image.message;
    png_image_free(&image);
    out.clear();
    return "corrupt PNG: " + why;
  }
  width = static_cast<int>(image.width);
  height = static_cast<int>(image.height);
  return "";
}

}  // namespace quatview
