// Float images (1-4 channels) and their files: PFM (exact 32-bit floats) and 16-bit PNG, for the
// renderer's measuring modes (object-space coordinates 0-1, linear depth in scene units).
#pragma once

#include <string>
#include <vector>

#include "image/image.h"  // ImageError, kMaxImageDimension

namespace quatview {

// Rows top first, tightly packed, `channels` floats per pixel (e.g. 1 = depth, 3 = RGB, 4 = RGBA).
struct FloatImage {
  int width = 0;            // pixels, >= 0
  int height = 0;           // pixels, >= 0
  int channels = 4;         // floats per pixel, 1-4
  std::vector<float> data;  // width*height*channels floats

  FloatImage() = default;
  // A w x h image of c channels, every value 0.0f; throws std::invalid_argument if w or h < 0 or c is not 1-4.
  FloatImage(int w, int h, int c);

  // Pointer to the `channels` floats of pixel (x, y); 0 <= x < width, 0 <= y < height (0 = top row), unchecked.
  float* pixel(int x, int y);
  // Read-only pointer to the floats of pixel (x, y); same ranges as above.
  const float* pixel(int x, int y) const;
};

// Reverses the row order in place (GL reads rows bottom-up).
void flipRows(FloatImage& image);

// Writes a 1-channel image as "Pf" (greyscale) or a 3-channel one as "PF" (RGB) PFM: header
// "Pf\n<w> <h>\n-1.0\n", then little-endian floats, bottom row first; every bit pattern (NaN, inf, -0.0,
// denormals) is kept. Throws std::invalid_argument for 2 or 4 channels (PFM has no alpha: the caller chooses
// what to drop), ImageError "invalid image: <detail>" (size not 1x1 to 16384x16384, data size wrong) or
// "write failed: <strerror>", and InputError/SystemError like writePng: written through an AtomicFile,
// so a failure leaves the previous target as it was.
void writePfm(const std::string& path, const FloatImage& image);

// Reads a "Pf" (1 channel) or "PF" (3 channels) PFM, either byte order (scale < 0 little-endian, > 0
// big-endian), bit-exact; the scale's magnitude is not applied. Header tokens are separated by any
// whitespace, with exactly one whitespace byte after the scale. Opened like readPng (regular files only).
// The claimed pixel data is checked against the file's size and then against maxBytes (width*height*
// channels*4) before anything is allocated. Throws ImageError "cannot open: <reason>",
// "not a PFM file", "corrupt PFM: unexpected end of file[ (detail)]", "corrupt PFM: bad size: <w> <h>" (not two whole
// numbers >= 1), "corrupt PFM: bad scale: <s>" (not a number, out of double's range, or 0),
// "corrupt PFM: non-finite scale: <s>", "corrupt PFM: extra bytes after the pixel data",
// "read failed: <strerror>", "image too large: WxH (limit 16384x16384)" or "image too large: WxH decodes
// to N bytes, more than the limit of M (--max-image-bytes)".
FloatImage readPfm(const std::string& path, std::uint64_t maxBytes = kDefaultMaxImageBytes);

// Writes a 16-bit PNG: 1 channel grey, 2 grey+alpha, 3 RGB, 4 RGBA. Each value is clamped to [0, 1] (NaN
// becomes 0), times 65535, rounded to nearest. IHDR/IDAT/IEND only and the same zlib settings as writePng,
// so equal images give equal bytes. Throws ImageError "invalid image: <detail>" or "write failed: <detail>",
// and InputError/SystemError like writePng (written through an AtomicFile).
void writePng16(const std::string& path, const FloatImage& image);

// The bytes writePng16 would write, in memory (for standard output). Throws ImageError like writePng16.
std::string encodePng16(const FloatImage& image);

// Reads any PNG with the channels it stores: grey 1, grey+alpha 2, RGB 3, RGBA 4; a palette becomes RGB,
// and a tRNS chunk (palette, grey or RGB) becomes an alpha channel. Samples of 1-8 bits become k / (2^bits - 1)
// (so 8-bit k / 255), 16-bit k / 65535, each the nearest float to that ratio; no gamma or colour conversion
// whatever gAMA/sRGB/iCCP say. Throws ImageError like readPng: "cannot open: <strerror>", "not a PNG file",
// "corrupt PNG: <detail>" ("corrupt PNG: unexpected end of file" for a truncated file, IEND included),
// "image too large: WxH (limit 16384x16384)" or, when the float result (width*height*channels*4 bytes,
// plus the decoded rows for an interlaced file) is over maxBytes, "image too large: WxH decodes to N
// bytes, more than the limit of M (--max-image-bytes)", checked before allocating.
FloatImage readPngFloat(const std::string& path, std::uint64_t maxBytes = kDefaultMaxImageBytes);

}  // namespace quatview
