// RGBA8 images and the error of every image reader and writer (their files: png.h, pfm.h, image_sink.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatview {

// Largest width or height the image readers accept (pixels); bounds the allocation for a hostile file to 1 GiB.
inline constexpr int kMaxImageDimension = 16384;

// Default budget of the image readers: the bytes a decoded image may take (width*height*channels*bytes per
// sample of what the reader returns), checked against the header before anything is allocated, so a small
// file that declares a huge image (a zlib bomb) costs at most this. 256 MiB is an 8192x8192 RGBA8 image
// (4096x4096 as RGBA floats); `--max-image-bytes N` on compare and verify raises it.
inline constexpr std::uint64_t kDefaultMaxImageBytes = std::uint64_t{256} << 20;

// An 8-bit RGBA image: 4 bytes per pixel (R, G, B, A; 0-255, straight alpha), top row first, no row padding.
struct Image {
  int width = 0;                   // pixels, >= 0
  int height = 0;                  // pixels, >= 0
  std::vector<std::uint8_t> rgba;  // width*height*4 bytes

  Image() = default;
  // A w x h image with every byte zero (transparent black); throws std::invalid_argument if w or h < 0.
  Image(int w, int h);

  // Pointer to the 4 bytes of pixel (x, y); 0 <= x < width, 0 <= y < height (0 = top row), unchecked.
  std::uint8_t* pixel(int x, int y);
  // Read-only pointer to the 4 bytes of pixel (x, y); same ranges as above.
  const std::uint8_t* pixel(int x, int y) const;
};

// An image I/O or comparison failure; what() is the reason only (callers add the path).
struct ImageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Reverses the row order in place (turns OpenGL's bottom-row-first readback into top-row-first);
// throws ImageError "invalid image: ..." if rgba.size() != width*height*4.
void flipRows(Image& image);

}  // namespace quatview
