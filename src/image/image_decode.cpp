#include "image/image_decode.h"

#include <webp/decode.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstring>
#include <thread>

#include "image/png.h"
#include "image/stb_decode.h"

namespace quatview {
namespace {

bool isPng(const unsigned char* bytes, std::size_t size) {
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return size >= 8 && std::memcmp(bytes, kSignature, 8) == 0;
}

bool isWebp(const unsigned char* bytes, std::size_t size) {
  return size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0;
}

// stb_image's PNG decoder grows its buffer to the length an IDAT chunk declares before it reads the
// chunk, so 40 bytes of PNG can ask for 2 GiB. Returns why the chunks do not fit in the data, or "".
std::string pngChunkProblem(const unsigned char* bytes, std::size_t size) {
  std::size_t offset = 8;
  while (size - offset >= 8) {
    const std::uint32_t length = static_cast<std::uint32_t>(bytes[offset]) << 24 |
                                 static_cast<std::uint32_t>(bytes[offset + 1]) << 16 |
                                 static_cast<std::uint32_t>(bytes[offset + 2]) << 8 | bytes[offset + 3];
    std::string type;
    for (std::size_t i = 4; i < 8; ++i) {
      const char c = static_cast<char>(bytes[offset + i]);
      type += std::isalpha(static_cast<unsigned char>(c)) ? c : '?';
    }
    const std::size_t left = size - offset - 8;
    if (length > left)
      return "PNG chunk " + type + " at byte " + std::to_string(offset) + " declares " + std::to_string(length) +
             " bytes but only " + std::to_string(left) + " follow";
    if (type == "IEND") break;
    offset += 8 + std::size_t{length} + std::min<std::size_t>(4, left - length);  // + CRC
  }
  return "";
}

}  // namespace

std::string readImageHeader(const unsigned char* bytes, std::size_t size, ImageHeader& header) {
  if (bytes == nullptr || size == 0) return "has no image data";
  if (size > static_cast<std::size_t>(INT_MAX)) return "is larger than 2 GiB";
  if (isWebp(bytes, size)) {
    header.format = "WebP";
    if (!WebPGetInfo(bytes, size, &header.width, &header.height)) return "is not a WebP image libwebp can read";
    header.bytesPerChannel = 1;
    return "";
  }
  if (size >= 12 && std::memcmp(bytes, "\xABKTX 20\xBB\r\n\x1A\n", 12) == 0) {
    header.format = "KTX2";  // KHR_texture_basisu: no Debian transcoder; its textures use their fallback
    return "";
  }
  if (isPng(bytes, size)) {
    if (std::string problem = pngChunkProblem(bytes, size); !problem.empty()) return problem;
    header.format = "PNG";
  }
  StbHeader stb;
  if (const std::string why = readStbHeader(bytes, size, stb); !why.empty())
    return "is not an image quatview can decode (PNG, JPEG, WebP, BMP, GIF, ...): " + why;
  if (header.format.empty()) header.format = "other";
  header.width = stb.width, header.height = stb.height, header.bytesPerChannel = stb.bytesPerChannel;
  return "";
}

std::string decodeImage(const unsigned char* bytes, std::size_t size, const ImageHeader& header, DecodedImage& out) {
  if (header.format == "WebP") {
    // Decoded straight into the final buffer (its size is the header's, already within budget).
    out.pixels.resize(std::size_t(header.width) * std::size_t(header.height) * 4);
    const int stride = header.width * 4;
    if (!WebPDecodeRGBAInto(bytes, size, out.pixels.data(), out.pixels.size(), stride)) {
      out.pixels.clear();
      return "corrupt WebP data";
    }
    out.width = header.width, out.height = header.height, out.bits = 8;
    return "";
  }
  if (header.format == "KTX2") return "KTX2 (Basis Universal) images need a transcoder quatview does not have";
  const std::uint64_t headerBytes = std::uint64_t(header.width) * std::uint64_t(header.height) * 4;
  if (header.format == "PNG" && header.bytesPerChannel == 1) {
    // Within the size the caller checked from the header (libpng reads the same IHDR).
    try {
      decodePngRgba8(bytes, size, headerBytes, out.width, out.height, out.pixels);
    } catch (const ImageError& e) {
      out.pixels.clear();
      return e.what();
    }
    out.bits = 8;
    return "";
  }
  // The rest through stb_image, as tinygltf would: 16-bit PNGs keep 16 bits, everything else 8.
  const bool sixteen = header.bytesPerChannel == 2;
  int w = 0, h = 0;
  if (std::string problem = decodeStbRgba(bytes, size, sixteen, w, h, out.pixels); !problem.empty()) return problem;
  if (w != header.width || h != header.height) {
    out.pixels.clear();
    return "its decoded size differs from its header";
  }
  out.width = w, out.height = h, out.bits = sixteen ? 16 : 8;
  return "";
}

void decodeImages(const std::vector<EncodedImage>& images, std::vector<DecodedImage>& out,
                  std::vector<std::string>& problems) {
  out.assign(images.size(), DecodedImage{});
  problems.assign(images.size(), std::string());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < images.size(); i = next++)
      problems[i] = decodeImage(images[i].bytes.data(), images[i].bytes.size(), images[i].header, out[i]);
  };
  const std::size_t workers = std::min<std::size_t>(images.size(), std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> helpers;
  for (std::size_t t = 1; t < workers; ++t) helpers.emplace_back(work);
  work();
  for (std::thread& t : helpers) t.join();
}

}  // namespace quatview
