#pragma once
// Texture images decoded by format, chosen from their bytes: 8-bit PNG by libpng (png.h), WebP by
// libwebp (EXT_texture_webp), JPEG, 16-bit PNG and the rest stb_image reads by stb_image (stb_decode.h).
// The header is read first, so the caller can check the size against its budget before anything is
// decoded.
#include <cstddef>
#include <string>
#include <vector>

namespace quatview {

struct ImageHeader {
  std::string format;  // "PNG", "WebP", "KTX2" (never decoded), "other" (whatever stb_image reads)
  int width = 0, height = 0;
  int bytesPerChannel = 1;  // as decoded: 2 for 16-bit PNGs; 4 for what stb_image decodes through floats (HDR)
};

// Reads the header; returns "" or why the bytes are not an image quatview can decode.
std::string readImageHeader(const unsigned char* bytes, std::size_t size, ImageHeader& header);

// RGBA, rows top first, 8 or 16 bits per channel (16-bit samples in the machine's byte order).
struct DecodedImage {
  int width = 0, height = 0, bits = 8;
  std::vector<unsigned char> pixels;
};

// Decodes an image whose header readImageHeader read; returns "" or why not.
std::string decodeImage(const unsigned char* bytes, std::size_t size, const ImageHeader& header, DecodedImage& out);

// An image whose header was read and checked, waiting to be decoded.
struct EncodedImage {
  std::vector<unsigned char> bytes;
  ImageHeader header;
};

// Decodes every image, spread over the machine's cores (each one independent): out[i] and problems[i]
// ("" or why not) for images[i].
void decodeImages(const std::vector<EncodedImage>& images, std::vector<DecodedImage>& out,
                  std::vector<std::string>& problems);

}  // namespace quatview
