#include "image/image.h"

#include <algorithm>
#include <cassert>

#include "image/file_internal.h"

namespace quatview {

namespace {

std::size_t byteCount(int w, int h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(w) + "x" + std::to_string(h));
  }
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
}

std::size_t pixelOffset(int width, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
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

void flipRows(Image& image) {
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
  image_files::requireConsistent(image);
  std::uint8_t* rows = image.rgba.data();
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(rows + static_cast<std::size_t>(top) * rowBytes,
                     rows + static_cast<std::size_t>(top + 1) * rowBytes,
                     rows + static_cast<std::size_t>(bottom) * rowBytes);
  }
}

}  // namespace quatview
