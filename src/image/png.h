// PNG files and bytes, read and written by libpng: the one PNG codec of the program. Every reader checks
// the header's size against its budget before it allocates; every writer writes IHDR/IDAT/IEND only, so
// equal images give equal bytes. Where an image goes by its path (PNG or PFM, a file or standard output):
// image_sink.h.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "image/float_image.h"
#include "image/image.h"

namespace quatview {

// Reads any PNG (gray, palette, RGB, with or without alpha/tRNS, 1-16 bits) as RGBA8. 16-bit samples are
// scaled to 8 bits; files without gAMA/sRGB are taken as sRGB, a non-sRGB gAMA is converted to sRGB.
// Opened only if it is a regular file (openRegularFileStream: a FIFO or device is refused, never blocks).
// Throws ImageError "cannot open: <reason>", "not a PNG file", "corrupt PNG: <detail>",
// "image too large: WxH (limit 16384x16384)" or, when width*height*4 > maxBytes (checked before
// allocating), "image too large: WxH decodes to N bytes, more than the limit of M (--max-image-bytes)".
Image readPng(const std::string& path, std::uint64_t maxBytes = kDefaultMaxImageBytes);

// Decodes the PNG in bytes[0, size) exactly as readPng decodes a file, into `out` (resized to
// width*height*4; a texture's final buffer, so no copy follows). Throws ImageError "not a PNG file",
// "corrupt PNG: <detail>", "image too large: WxH (limit 16384x16384)" or, when width*height*4 > maxBytes
// (checked before allocating), "image too large: WxH decodes to N bytes, ...".
void decodePngRgba8(const unsigned char* bytes, std::size_t size, std::uint64_t maxBytes, int& width, int& height,
                    std::vector<unsigned char>& out);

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
