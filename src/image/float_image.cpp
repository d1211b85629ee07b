#include "image/float_image.h"

#include <png.h>

#include <algorithm>

#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <sys/stat.h>

#include "image/png_internal.h"

namespace quatview {

namespace {

using png_internal::FilePtr;
using png_internal::sizeText;

std::size_t valueCount(int w, int h, int c) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("FloatImage: negative size " + sizeText(w, h));
  }
  if (c < 1 || c > 4) throw std::invalid_argument("FloatImage: " + std::to_string(c) + " channels (need 1-4)");
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c);
}

// FloatImage is a plain struct, so callers can break its invariants; fail loudly rather than overrun.
void requireConsistent(const FloatImage& image) {
  if (image.channels < 1 || image.channels > 4) {
    throw ImageError("invalid image: " + std::to_string(image.channels) + " channels (need 1-4)");
  }
  if (image.width < 0 || image.height < 0 ||
      image.data.size() != valueCount(image.width, image.height, image.channels)) {
    throw ImageError("invalid image: " + std::to_string(image.data.size()) + " floats for " +
                     sizeText(image.width, image.height) + " with " + std::to_string(image.channels) + " channels");
  }
}

// Both writers take 1x1 to 16384x16384, what the readers accept.
void requireWritableSize(const FloatImage& image, const char* format) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageDimension || image.height > kMaxImageDimension) {
    throw ImageError("invalid image: size " + sizeText(image.width, image.height) + " (" + format + " needs 1x1 to " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
}

// ---- PFM ----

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

void writePfm(const std::string& path, const FloatImage& image) {
  requireConsistent(image);
  if (image.channels != 1 && image.channels != 3) {
    throw std::invalid_argument("writePfm: PFM holds 1 or 3 channels, not " + std::to_string(image.channels));
  }
  requireWritableSize(image, "PFM");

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
  png_internal::commitOutput(file);
}

FloatImage readPfm(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = png_internal::openInput(path);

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
  png_internal::requireWithinBudget(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height),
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

// ---- 16-bit PNG ----

namespace {

std::uint16_t toUnorm16(float value) {
  const double clamped = value > 0.0f ? (value < 1.0f ? static_cast<double>(value) : 1.0) : 0.0;  // NaN -> 0
  return static_cast<std::uint16_t>(std::lround(clamped * 65535.0));
}

int colorTypeFor(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 2: return PNG_COLOR_TYPE_GRAY_ALPHA;
    case 3: return PNG_COLOR_TYPE_RGB;
    default: return PNG_COLOR_TYPE_RGB_ALPHA;
  }
}

// State shared with the libpng read callbacks; trivially destructible for the same reason as PngWriteJob.
// png and info are freed by PngReader, which lives in a frame no longjmp crosses.
struct PngReadJob {
  png_structp png;
  png_infop info;
  std::FILE* file;
  char message[256];
};

void onPngReadError(png_structp png, png_const_charp message) {
  auto* job = static_cast<PngReadJob*>(png_get_error_ptr(png));
  std::snprintf(job->message, sizeof job->message, "%s", message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

void onPngReadWarning(png_structp, png_const_charp) {}  // e.g. a bad ancillary chunk, which libpng skips

struct PngReader {
  PngReadJob job{};
  PngReader() = default;
  PngReader(const PngReader&) = delete;
  PngReader& operator=(const PngReader&) = delete;
  ~PngReader() {
    if (job.png != nullptr) png_destroy_read_struct(&job.png, job.info != nullptr ? &job.info : nullptr, nullptr);
  }
};

// The read steps below each return false with job->message set if libpng fails. C-style on purpose, like
// encodePng: each sets its own setjmp target, and nothing with a destructor lives in their frames.

bool beginPngRead(PngReadJob* job) {
  job->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, job, onPngReadError, onPngReadWarning);
  if (job->png == nullptr) {
    std::snprintf(job->message, sizeof job->message, "out of memory");
    return false;
  }
  job->info = png_create_info_struct(job->png);
  if (job->info == nullptr) {
    std::snprintf(job->message, sizeof job->message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_init_io(job->png, job->file);
  png_read_info(job->png, job->info);
  return true;
}

// Palette to RGB, 1-4 bit grey to 8 bits (scaled to 0-255), tRNS to alpha; 16-bit stays 16-bit and no gamma
// transform is set, so samples come out as stored. Sets *passes (7 if Adam7-interlaced, else 1).
bool setPngTransforms(PngReadJob* job, int* passes) {
  if (setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_set_expand(job->png);
  *passes = png_set_interlace_handling(job->png);
  png_read_update_info(job->png, job->info);
  return true;
}

bool readPngRows(PngReadJob* job, png_bytepp rows, png_uint_32 count) {
  if (setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_read_rows(job->png, rows, nullptr, count);
  return true;
}

bool endPngRead(PngReadJob* job) {
  if (setjmp(png_jmpbuf(job->png)) != 0) return false;
  png_read_end(job->png, nullptr);  // checks the chunks after the image data, through IEND
  return true;
}

// libpng's stdio reader says "Read Error" for any short read; name the common cause instead.
ImageError corruptPng(const PngReadJob& job) {
  if (std::feof(job.file)) return ImageError("corrupt PNG: unexpected end of file");
  const char* detail = job.message[0] != '\0' ? job.message : "unknown libpng error";
  return ImageError(std::string("corrupt PNG: ") + detail);
}

// One row of expanded samples (big-endian if 16-bit) to floats.
void convertRow(const png_byte* row, std::size_t samples, int bitDepth, float* out) {
  if (bitDepth == 16) {
    for (std::size_t i = 0; i < samples; ++i) {
      const auto value = static_cast<unsigned>((row[2 * i] << 8) | row[2 * i + 1]);
      out[i] = static_cast<float>(value) / 65535.0f;
    }
  } else {
    for (std::size_t i = 0; i < samples; ++i) out[i] = static_cast<float>(row[i]) / 255.0f;
  }
}

}  // namespace

namespace {

// A 16-bit PNG's rows (big-endian samples) and the job that writes them; the job points into `rows`
// (moving a vector keeps its buffer).
struct Png16 {
  std::vector<std::uint8_t> rows;
  png_internal::PngWriteJob job;
};

Png16 png16(const FloatImage& image) {
  requireConsistent(image);
  requireWritableSize(image, "PNG");
  Png16 png;
  png.rows.resize(image.data.size() * 2);  // PNG's 16-bit samples are big-endian
  for (std::size_t i = 0; i < image.data.size(); ++i) {
    const std::uint16_t value = toUnorm16(image.data[i]);
    png.rows[2 * i] = static_cast<std::uint8_t>(value >> 8);
    png.rows[2 * i + 1] = static_cast<std::uint8_t>(value & 0xff);
  }
  const auto width = static_cast<png_uint_32>(image.width);
  png.job = {nullptr,
             png.rows.data(),
             width,
             static_cast<png_uint_32>(image.height),
             16,
             colorTypeFor(image.channels),
             static_cast<std::size_t>(width) * static_cast<std::size_t>(image.channels) * 2,
             {}};
  return png;
}

}  // namespace

void writePng16(const std::string& path, const FloatImage& image) {
  const Png16 png = png16(image);
  png_internal::writePngFile(path, png.job);
}

std::string encodePng16(const FloatImage& image) {
  const Png16 png = png16(image);
  return png_internal::encodePngBytes(png.job);
}

FloatImage readPngFloat(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = png_internal::openPng(path);
  PngReader reader;
  PngReadJob& job = reader.job;
  job.file = file.get();
  if (!beginPngRead(&job)) throw corruptPng(job);
  const png_uint_32 width = png_get_image_width(job.png, job.info);
  const png_uint_32 height = png_get_image_height(job.png, job.info);
  png_internal::requireReadableSize(width, height);  // before allocating

  int passes = 1;
  if (!setPngTransforms(&job, &passes)) throw corruptPng(job);
  const int channels = png_get_channels(job.png, job.info);
  const int bitDepth = png_get_bit_depth(job.png, job.info);
  const std::size_t samples = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  const std::size_t rowBytes = png_get_rowbytes(job.png, job.info);
  if (channels < 1 || channels > 4 || (bitDepth != 8 && bitDepth != 16) ||
      rowBytes != samples * static_cast<std::size_t>(bitDepth / 8)) {  // png_set_expand guarantees this
    throw ImageError("corrupt PNG: unexpected layout: " + std::to_string(channels) + " channels of " +
                     std::to_string(bitDepth) + " bits");
  }
  // The float result, and for Adam7 the whole decoded image besides, before allocating either.
  const auto perPixel = static_cast<std::uint64_t>(channels) * (4 + (passes > 1 ? bitDepth / 8 : 0));
  png_internal::requireWithinBudget(width, height, perPixel, maxBytes);

  FloatImage image(static_cast<int>(width), static_cast<int>(height), channels);
  if (passes == 1) {  // one row buffer suffices
    std::vector<png_byte> row(rowBytes);
    png_bytep rowPointer = row.data();
    for (int y = 0; y < image.height; ++y) {
      if (!readPngRows(&job, &rowPointer, 1)) throw corruptPng(job);
      convertRow(row.data(), samples, bitDepth, image.pixel(0, y));
    }
  } else {  // Adam7 fills every row over 7 passes, so it needs the whole image
    std::vector<png_byte> pixels(rowBytes * height);
    std::vector<png_bytep> rowPointers(height);
    for (png_uint_32 y = 0; y < height; ++y) rowPointers[y] = pixels.data() + y * rowBytes;
    for (int pass = 0; pass < passes; ++pass) {
      if (!readPngRows(&job, rowPointers.data(), height)) throw corruptPng(job);
    }
    for (int y = 0; y < image.height; ++y) {
      convertRow(rowPointers[static_cast<std::size_t>(y)], samples, bitDepth, image.pixel(0, y));
    }
  }
  if (!endPngRead(&job)) throw corruptPng(job);
  return image;
}

}  // namespace quatview
