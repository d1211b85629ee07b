#include "image/image.h"

#include <png.h>

#include <algorithm>
#include <cassert>
#include <cstdio>
#include <cstring>
#include <memory>

#include "image/png_internal.h"

namespace quatview {

namespace {

using png_internal::FilePtr;
using png_internal::sizeText;

std::size_t byteCount(int w, int h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(w) + "x" + std::to_string(h));
  }
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
}

std::size_t pixelOffset(int width, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
}

// Image is a plain struct, so callers can break the size/buffer invariant; fail loudly rather than overrun.
void requireConsistent(const Image& image) {
  if (image.width < 0 || image.height < 0 || image.rgba.size() != byteCount(image.width, image.height)) {
    throw ImageError("invalid image: " + std::to_string(image.rgba.size()) + " bytes for " +
                     sizeText(image.width, image.height) + " RGBA");
  }
}

// Frees libpng's simplified-API state on every exit path (png_image_free is idempotent).
struct PngImageGuard {
  png_image image;
  PngImageGuard() {
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
  }
  ~PngImageGuard() { png_image_free(&image); }
  PngImageGuard(const PngImageGuard&) = delete;
  PngImageGuard& operator=(const PngImageGuard&) = delete;
};

// libpng's stdio reader says "Read Error" for any short read; name the common cause instead.
ImageError corruptPng(const png_image& image, std::FILE* file) {
  if (std::feof(file)) return ImageError("corrupt PNG: unexpected end of file");
  const char* detail = image.message[0] != '\0' ? image.message : "unknown libpng error";
  return ImageError(std::string("corrupt PNG: ") + detail);
}

}  // namespace

Image::Image(int w, int h) : width(w), height(h), rgba(byteCount(w, h)) {}

std::uint8_t* Image::pixel(int x, int y) {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  return rgba.data() + pixelOffset(width, x, y);
}

const std::uint8_t* Image::pixel(int x, int y) const {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  return rgba.data() + pixelOffset(width, x, y);
}

Image readPng(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = png_internal::openPng(path);

  PngImageGuard guard;
  png_image& png = guard.image;
  if (png_image_begin_read_from_stdio(&png, file.get()) == 0) throw corruptPng(png, file.get());
  png_internal::requireReadableSize(png.width, png.height);               // before allocating
  png_internal::requireWithinBudget(png.width, png.height, 4, maxBytes);  // the RGBA8 result
  png.format = PNG_FORMAT_RGBA;
  // Untagged 16-bit files are otherwise assumed linear and gamma-encoded on the way to 8 bits; treat them
  // like 8-bit files (sRGB) so 0x8080 reads as 128, not 188.
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;

  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    throw corruptPng(png, file.get());
  }
  return image;
}

namespace {

// The PNG of an RGBA8 image: checked, rows straight from the image.
png_internal::PngWriteJob rgbaJob(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageDimension || image.height > kMaxImageDimension) {
    throw ImageError("invalid image: size " + sizeText(image.width, image.height) + " (PNG needs 1x1 to " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
  requireConsistent(image);
  const auto width = static_cast<png_uint_32>(image.width);
  return {nullptr,
          image.rgba.data(),
          width,
          static_cast<png_uint_32>(image.height),
          8,
          PNG_COLOR_TYPE_RGB_ALPHA,
          static_cast<std::size_t>(width) * 4,
          {}};
}

}  // namespace

void writePng(const std::string& path, const Image& image) { png_internal::writePngFile(path, rgbaJob(image)); }

std::string encodePng(const Image& image) { return png_internal::encodePngBytes(rgbaJob(image)); }

void flipRows(Image& image) {
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
  requireConsistent(image);
  std::uint8_t* rows = image.rgba.data();
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(rows + static_cast<std::size_t>(top) * rowBytes,
                     rows + static_cast<std::size_t>(top + 1) * rowBytes,
                     rows + static_cast<std::size_t>(bottom) * rowBytes);
  }
}

}  // namespace quatview
