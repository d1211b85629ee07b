#include "image/float_image.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace quatview {

namespace {

std::size_t valueCount(int w, int h, int c) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("FloatImage: negative size " + std::to_string(w) + "x" + std::to_string(h));
  }
  if (c < 1 || c > 4) throw std::invalid_argument("FloatImage: " + std::to_string(c) + " channels (need 1-4)");
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c);
}

}  // namespace

FloatImage::FloatImage(int w, int h, int c) : width(w), height(h), channels(c), data(valueCount(w, h, c)) {}

float* FloatImage::pixel(int x, int y) {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  return data.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                           static_cast<std::size_t>(channels);
}

const float* FloatImage::pixel(int x, int y) const {
  assert(x >= 0 && x < width && y >= 0 && y < height);
  return data.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                           static_cast<std::size_t>(channels);
}

void flipRows(FloatImage& image) {
  const auto row = static_cast<std::ptrdiff_t>(image.width) * image.channels;
  for (int y = 0; y < image.height / 2; ++y)
    std::swap_ranges(image.data.begin() + row * y, image.data.begin() + row * (y + 1),
                     image.data.begin() + row * (image.height - 1 - y));
}

}  // namespace quatview
