#include "image/pfm.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <sys/stat.h>

#include "image/file_internal.h"

namespace quatview {

namespace {

using image_files::FilePtr;
using image_files::requireConsistent;
using image_files::requireWritableSize;
using image_files::sizeText;

std::uint32_t floatBits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

float bitsFloat(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

// Whitespace as the PNM family defines it (the header is ASCII).
bool isHeaderSpace(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

ImageError readFailure(std::FILE* file) {
  if (std::ferror(file)) return ImageError(std::string("read failed: ") + std::strerror(errno));
  return ImageError("corrupt PFM: unexpected end of file");
}

// Longest header token kept; anything longer is no valid size or scale, and stops a garbage file being read whole.
constexpr std::size_t kMaxTokenLength = 64;

struct HeaderToken {
  std::string text;  // the bytes read, at most kMaxTokenLength
  bool tooLong = false;
};

// Skips whitespace, then reads one token and the single whitespace byte that ends it (or kMaxTokenLength bytes).
HeaderToken readToken(std::FILE* file) {
  int c;
  do {
    c = std::getc(file);
    if (c == EOF) throw readFailure(file);
  } while (isHeaderSpace(c));
  HeaderToken token;
  while (!isHeaderSpace(c)) {
    if (token.text.size() == kMaxTokenLength) {  // stop here: the rest is read as the next token
      std::ungetc(c, file);
      token.tooLong = true;
      return token;
    }
    token.text.push_back(static_cast<char>(c));
    c = std::getc(file);
    if (c == EOF) throw readFailure(file);
  }
  return token;
}

// The token as shown in a message: printable ASCII, other bytes as '?', "..." if it was cut short.
std::string shown(const HeaderToken& token) {
  std::string text = token.text;
  for (char& ch : text) {
    if (ch < 0x21 || ch > 0x7e) ch = '?';
  }
  return token.tooLong ? text + "..." : text;
}

// A width or height: decimal digits only. Returns the number without leading zeros ("" if not a number
// or zero); the caller compares it with the limit, so any length of digits is handled.
std::string sideDigits(const HeaderToken& token) {
  if (token.tooLong || token.text.empty()) return "";
  for (char ch : token.text) {
    if (ch < '0' || ch > '9') return "";
  }
  const std::size_t first = token.text.find_first_not_of('0');
  return first == std::string::npos ? "" : token.text.substr(first);
}

bool sideWithinLimit(const std::string& digits) {
  return digits.size() <= 5 && std::stoi(digits) <= kMaxImageDimension;
}

}  // namespace

void writePfm(const std::string& path, const FloatImage& image) {
  requireConsistent(image);
  if (image.channels != 1 && image.channels != 3) {
    throw std::invalid_argument("writePfm: PFM holds 1 or 3 channels, not " + std::to_string(image.channels));
  }
  requireWritableSize(image.width, image.height, "PFM");

  AtomicFile file(path);
  const std::string header = std::string(image.channels == 1 ? "Pf" : "PF") + "\n" + std::to_string(image.width) + " " +
                             std::to_string(image.height) + "\n-1.0\n";
  const std::size_t rowFloats = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels);
  std::vector<unsigned char> row(rowFloats * 4);
  errno = 0;
  if (std::fwrite(header.data(), 1, header.size(), file.stream()) != header.size())
    throw ImageError(std::string("write failed: ") + std::strerror(errno));
  for (int y = image.height - 1; y >= 0; --y) {  // PFM stores the bottom row first
    const float* values = image.pixel(0, y);
    for (std::size_t i = 0; i < rowFloats; ++i) {
      const std::uint32_t bits = floatBits(values[i]);
      for (int b = 0; b < 4; ++b)
        row[i * 4 + static_cast<std::size_t>(b)] = static_cast<unsigned char>(bits >> (8 * b));
    }
    if (std::fwrite(row.data(), 1, row.size(), file.stream()) != row.size())
      throw ImageError(std::string("write failed: ") + std::strerror(errno));
  }
  image_files::commitOutput(file);
}

FloatImage readPfm(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = image_files::openInput(path);

  // "Pf" or "PF", then whitespace. A prefix of that is a truncated PFM, anything else is not one.
  unsigned char magic[3];
  const std::size_t got = std::fread(magic, 1, sizeof magic, file.get());
  if (got < sizeof magic && std::ferror(file.get())) {
    throw ImageError(std::string("read failed: ") + std::strerror(errno));
  }
  if (got == 0 || magic[0] != 'P' || (got >= 2 && magic[1] != 'f' && magic[1] != 'F') ||
      (got == 3 && !isHeaderSpace(magic[2]))) {
    throw ImageError("not a PFM file");
  }
  if (got < sizeof magic) throw ImageError("corrupt PFM: unexpected end of file");
  const int channels = magic[1] == 'F' ? 3 : 1;

  const HeaderToken widthToken = readToken(file.get());
  const HeaderToken heightToken = readToken(file.get());
  const std::string widthDigits = sideDigits(widthToken);
  const std::string heightDigits = sideDigits(heightToken);
  if (widthDigits.empty() || heightDigits.empty()) {
    throw ImageError("corrupt PFM: bad size: " + shown(widthToken) + " " + shown(heightToken));
  }
  if (!sideWithinLimit(widthDigits) || !sideWithinLimit(heightDigits)) {  // before allocating
    throw ImageError("image too large: " + widthDigits + "x" + heightDigits + " (limit " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }

  // The scale's sign gives the byte order; it must be a finite, non-zero number (C locale, like the spec).
  const HeaderToken scaleToken = readToken(file.get());
  const char* first = scaleToken.text.data();
  const char* last = first + scaleToken.text.size();
  if (last - first >= 2 && first[0] == '+' && first[1] != '+' && first[1] != '-') ++first;
  double scale = 0;
  const std::from_chars_result parsed = std::from_chars(first, last, scale);
  // Out of range (1e999, 1e-999) counts as bad, like anything that is not a double.
  const bool number = !scaleToken.tooLong && first != last && parsed.ptr == last && parsed.ec == std::errc();
  if (!number) throw ImageError("corrupt PFM: bad scale: " + shown(scaleToken));
  if (!std::isfinite(scale)) throw ImageError("corrupt PFM: non-finite scale: " + shown(scaleToken));
  if (scale == 0) throw ImageError("corrupt PFM: bad scale: " + shown(scaleToken));
  const bool littleEndian = scale < 0;

  // The claimed pixel data against what the file holds, then against the budget, before allocating: a
  // header of a few bytes can claim 16384x16384 (1 GiB of floats).
  const int width = std::stoi(widthDigits), height = std::stoi(heightDigits);
  const std::uint64_t dataBytes =
      static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) * static_cast<std::uint64_t>(channels) * 4;
  struct stat status {};
  const long position = std::ftell(file.get());
  if (::fstat(fileno(file.get()), &status) != 0 || position < 0)
    throw ImageError(std::string("read failed: ") + std::strerror(errno));
  const auto following = static_cast<std::uint64_t>(status.st_size) - static_cast<std::uint64_t>(position);
  if (following < dataBytes) {
    throw ImageError("corrupt PFM: unexpected end of file (" + sizeText(width, height) + " with " +
                     std::to_string(channels) + (channels == 1 ? " channel" : " channels") + " needs " +
                     std::to_string(dataBytes) + " bytes of pixels, " + std::to_string(following) + " follow)");
  }
  if (following > dataBytes) throw ImageError("corrupt PFM: extra bytes after the pixel data");
  image_files::requireWithinBudget(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height),
                                   static_cast<std::uint64_t>(channels) * 4, maxBytes);

  FloatImage image(width, height, channels);
  const std::size_t rowFloats = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(channels);
  std::vector<unsigned char> row(rowFloats * 4);
  for (int y = image.height - 1; y >= 0; --y) {  // bottom row first
    if (std::fread(row.data(), 1, row.size(), file.get()) != row.size()) throw readFailure(file.get());
    float* values = image.pixel(0, y);
    for (std::size_t i = 0; i < rowFloats; ++i) {
      std::uint32_t bits = 0;
      for (int b = 0; b < 4; ++b) {
        const int shift = littleEndian ? 8 * b : 8 * (3 - b);
        bits |= static_cast<std::uint32_t>(row[i * 4 + static_cast<std::size_t>(b)]) << shift;
      }
      values[i] = bitsFloat(bits);
    }
  }
  // A misread header (e.g. "\r\n" after the scale) shifts the data; exact length catches that.
  if (std::getc(file.get()) != EOF) throw ImageError("corrupt PFM: extra bytes after the pixel data");
  if (std::ferror(file.get())) throw ImageError(std::string("read failed: ") + std::strerror(errno));
  return image;
}

}  // namespace quatview
