// RGBA8 images and PNG file I/O.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace quatview {

// Largest width or height readPng accepts (pixels); bounds the allocation for a hostile file to 1 GiB.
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

// Reads any PNG (gray, palette, RGB, with or without alpha/tRNS, 1-16 bits) as RGBA8. 16-bit samples are
// scaled to 8 bits; files without gAMA/sRGB are taken as sRGB, a non-sRGB gAMA is converted to sRGB.
// Opened only if it is a regular file (openRegularFileStream: a FIFO or device is refused, never blocks).
// Throws ImageError "cannot open: <reason>", "not a PNG file", "corrupt PNG: <detail>",
// "image too large: WxH (limit 16384x16384)" or, when width*height*4 > maxBytes (checked before
// allocating), "image too large: WxH decodes to N bytes, more than the limit of M (--max-image-bytes)".
Image readPng(const std::string& path, std::uint64_t maxBytes = kDefaultMaxImageBytes);

// Writes image as an RGBA8 PNG (IHDR/IDAT/IEND only, so identical pixels give identical bytes), tuned for
// speed over size (zlib level 1, Up filter), through an AtomicFile (core/files.h): a temporary in the
// target's folder renamed over the target only when complete, so on any failure the previous file stays as
// it was and only the temporary is removed. Throws ImageError "invalid image: <detail>" or
// "write failed: <detail>"; InputError when the target exists and is not a regular file (a device, FIFO or
// directory is never written through or unlinked) or its folder does not exist; SystemError when the
// temporary cannot be made or renamed (e.g. a read-only folder).
void writePng(const std::string& path, const Image& image);

// The bytes writePng would write, in memory (for standard output, which is written complete or not at
// all). Throws ImageError "invalid image: <detail>" or "encode failed: <detail>".
std::string encodePng(const Image& image);

// Reverses the row order in place (turns OpenGL's bottom-row-first readback into top-row-first);
// throws ImageError "invalid image: ..." if rgba.size() != width*height*4.
void flipRows(Image& image);

}  // namespace quatview
