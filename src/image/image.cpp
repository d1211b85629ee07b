#include "image/image.h"

#include <png.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace quatview {

namespace {

// Speed matters more than size: level 1 with the Up filter measured ~2x faster than libpng's default
// (level 6, adaptive filters) at ~25% more bytes on rendered frames.
constexpr int kZlibLevel = 1;
constexpr int kPngFilters = PNG_FILTER_UP;

std::size_t byteCount(int w, int h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: negative size " + std::to_string(w) + "x" + std::to_string(h));
  }
  return static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4;
}

std::size_t pixelOffset(int width, int x, int y) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
}

std::string sizeText(long long w, long long h) { return std::to_string(w) + "x" + std::to_string(h); }

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Image is a plain struct, so callers can break the size/buffer invariant; fail loudly rather than overrun.
void requireConsistent(const Image& image) {
  if (image.width < 0 || image.height < 0 || image.rgba.size() != byteCount(image.width, image.height)) {
    throw ImageError("invalid image: " + std::to_string(image.rgba.size()) + " bytes for " +
                     sizeText(image.width, image.height) + " RGBA");
  }
}

// Frees libpng's simplified-API state on every exit path (png_image_free is idempotent).
struct PngImageGuard {
  png_image image;
  PngImageGuard() {
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
  }
  ~PngImageGuard() { png_image_free(&image); }
  PngImageGuard(const PngImageGuard&) = delete;
  PngImageGuard& operator=(const PngImageGuard&) = delete;
};

// libpng's stdio reader says "Read Error" for any short read; name the common cause instead.
ImageError corruptPng(const png_image& image, std::FILE* file) {
  if (std::feof(file)) return ImageError("corrupt PNG: unexpected end of file");
  const char* detail = image.message[0] != '\0' ? image.message : "unknown libpng error";
  return ImageError(std::string("corrupt PNG: ") + detail);
}

// State shared with the libpng write callbacks. It must stay trivially destructible: libpng reports errors
// by longjmp-ing back into encodePng, which skips destructors of everything in between.
struct PngWriteJob {
  std::FILE* file;
  const std::uint8_t* pixels;
  png_uint_32 width;
  png_uint_32 height;
  char message[256];
};

void onPngWriteError(png_structp png, png_const_charp message) {
  auto* job = static_cast<PngWriteJob*>(png_get_error_ptr(png));
  std::snprintf(job->message, sizeof job->message, "%s", message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // the writer's warnings are about our own settings

void writeToFile(png_structp png, png_bytep data, png_size_t length) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, job->file) != length) png_error(png, std::strerror(errno));
}

void flushFile(png_structp png) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  if (std::fflush(job->file) != 0) png_error(png, std::strerror(errno));
}

// Encodes job->pixels into job->file; on failure returns false with job->message set. C-style on purpose:
// nothing with a destructor may live in this frame or the callbacks, because of setjmp/longjmp.
bool encodePng(PngWriteJob* job) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, job, onPngWriteError, onPngWarning);
  if (png == nullptr) {
    std::snprintf(job->message, sizeof job->message, "out of memory");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(job->message, sizeof job->message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png)) != 0) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, job, writeToFile, flushFile);
  png_set_IHDR(png, info, job->width, job->height, 8, PNG_COLOR_TYPE_RGB_ALPHA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kPngFilters);
  png_write_info(png, info);  // no tIME/tEXt chunks are ever set, so the output is deterministic
  const std::size_t rowBytes = static_cast<std::size_t>(job->width) * 4;
  for (png_uint_32 y = 0; y < job->height; ++y) png_write_row(png, job->pixels + y * rowBytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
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

Image readPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw ImageError(std::string("cannot open: ") + std::strerror(errno));

  // Check the signature ourselves: libpng's messages do not separate "not a PNG" from "truncated PNG".
  png_byte signature[8];
  const std::size_t got = std::fread(signature, 1, sizeof signature, file.get());
  if (got < sizeof signature && std::ferror(file.get())) {  // e.g. the path is a directory
    throw ImageError(std::string("cannot open: ") + std::strerror(errno));
  }
  if (got == 0 || png_sig_cmp(signature, 0, got) != 0) throw ImageError("not a PNG file");
  if (got < sizeof signature) throw ImageError("corrupt PNG: unexpected end of file");
  if (std::fseek(file.get(), 0, SEEK_SET) != 0) {
    throw ImageError(std::string("cannot open: ") + std::strerror(errno));
  }

  PngImageGuard guard;
  png_image& png = guard.image;
  if (png_image_begin_read_from_stdio(&png, file.get()) == 0) throw corruptPng(png, file.get());
  // Reject before allocating: the header alone can claim up to 2^31 x 2^31 pixels.
  if (png.width > static_cast<png_uint_32>(kMaxImageDimension) ||
      png.height > static_cast<png_uint_32>(kMaxImageDimension)) {
    throw ImageError("image too large: " + sizeText(png.width, png.height) + " (limit " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
  png.format = PNG_FORMAT_RGBA;
  // Untagged 16-bit files are otherwise assumed linear and gamma-encoded on the way to 8 bits; treat them
  // like 8-bit files (sRGB) so 0x8080 reads as 128, not 188.
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;

  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0) {
    throw corruptPng(png, file.get());
  }
  return image;
}

void writePng(const std::string& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.width > kMaxImageDimension ||
      image.height > kMaxImageDimension) {
    throw ImageError("invalid image: size " + sizeText(image.width, image.height) + " (PNG needs 1x1 to " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
  requireConsistent(image);

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw ImageError(std::string("cannot open: ") + std::strerror(errno));
  PngWriteJob job{file, image.rgba.data(), static_cast<png_uint_32>(image.width),
                  static_cast<png_uint_32>(image.height), {}};
  bool ok = encodePng(&job);
  std::string failure = ok ? std::string() : std::string(job.message);
  // fclose flushes the stdio buffer, so a full disk may only show up here.
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    failure = std::strerror(errno);
  }
  if (!ok) {
    std::remove(path.c_str());  // never leave a truncated PNG behind
    throw ImageError("write failed: " + failure);
  }
}

void flipRows(Image& image) {
  const std::size_t rowBytes = static_cast<std::size_t>(image.width) * 4;
  requireConsistent(image);
  std::uint8_t* rows = image.rgba.data();
  for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
    std::swap_ranges(rows + static_cast<std::size_t>(top) * rowBytes,
                     rows + static_cast<std::size_t>(top + 1) * rowBytes,
                     rows + static_cast<std::size_t>(bottom) * rowBytes);
  }
}

}  // namespace quatview
