// Internal to quatview_image (image.cpp, float_image.cpp): the libpng and stdio plumbing both PNG
// readers and writers share, so 8-bit and 16-bit files get the same checks, messages and settings.
#pragma once

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "image/image.h"

namespace quatview::png_internal {

// Speed matters more than size: level 1 with the Up filter measured ~2x faster than libpng's default
// (level 6, adaptive filters) at ~25% more bytes on rendered frames.
inline constexpr int kZlibLevel = 1;
inline constexpr int kPngFilters = PNG_FILTER_UP;

inline std::string sizeText(long long w, long long h) { return std::to_string(w) + "x" + std::to_string(h); }

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Opens path for reading, checks the 8-byte PNG signature and rewinds to the start. Checks the signature
// itself because libpng's messages do not separate "not a PNG" from "truncated PNG". Throws ImageError
// "cannot open: <strerror>", "not a PNG file" or "corrupt PNG: unexpected end of file".
inline FilePtr openPng(const std::string& path) {
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw ImageError(std::string("cannot open: ") + std::strerror(errno));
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
  return file;
}

// Throws ImageError "image too large: WxH (limit 16384x16384)" if either side (pixels) is over the limit;
// call it on the header's size, before allocating: a header alone can claim up to 2^31 x 2^31 pixels.
inline void requireReadableSize(png_uint_32 width, png_uint_32 height) {
  if (width > static_cast<png_uint_32>(kMaxImageDimension) || height > static_cast<png_uint_32>(kMaxImageDimension)) {
    throw ImageError("image too large: " + sizeText(width, height) + " (limit " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
}

// State shared with the libpng write callbacks. It must stay trivially destructible: libpng reports errors
// by longjmp-ing back into encodePng, which skips destructors of everything in between.
struct PngWriteJob {
  std::FILE* file;
  const std::uint8_t* rows;  // height rows of rowBytes bytes each, top first, packed as PNG stores them
  png_uint_32 width;         // pixels
  png_uint_32 height;        // pixels
  int bitDepth;              // 8 or 16 (16-bit samples big-endian in rows)
  int colorType;             // PNG_COLOR_TYPE_*
  std::size_t rowBytes;
  char message[256];
};

inline void onPngWriteError(png_structp png, png_const_charp message) {
  auto* job = static_cast<PngWriteJob*>(png_get_error_ptr(png));
  std::snprintf(job->message, sizeof job->message, "%s", message != nullptr ? message : "unknown libpng error");
  png_longjmp(png, 1);
}

inline void onPngWarning(png_structp, png_const_charp) {}  // the writer's warnings are about our own settings

inline void writeToFile(png_structp png, png_bytep data, png_size_t length) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  if (std::fwrite(data, 1, length, job->file) != length) png_error(png, std::strerror(errno));
}

inline void flushFile(png_structp png) {
  auto* job = static_cast<PngWriteJob*>(png_get_io_ptr(png));
  if (std::fflush(job->file) != 0) png_error(png, std::strerror(errno));
}

// Encodes job->rows into job->file; on failure returns false with job->message set. C-style on purpose:
// nothing with a destructor may live in this frame or the callbacks, because of setjmp/longjmp.
inline bool encodePng(PngWriteJob* job) {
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
  png_set_IHDR(png, info, job->width, job->height, job->bitDepth, job->colorType, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kPngFilters);
  png_write_info(png, info);  // no tIME/tEXt chunks are ever set, so the output is deterministic
  for (png_uint_32 y = 0; y < job->height; ++y) png_write_row(png, job->rows + y * job->rowBytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// Closes a file written with stdio and throws ImageError("write failed: ...") when writing or closing
// failed (fclose flushes, so a full disk may only show there), removing the partial file first.
inline void closeWrittenFile(std::FILE* file, bool ok, std::string failure, const std::string& path) {
  if (std::fclose(file) != 0 && ok) {
    ok = false;
    failure = std::strerror(errno);
  }
  if (!ok) {
    std::remove(path.c_str());  // never leave a truncated file behind
    throw ImageError("write failed: " + failure);
  }
}

// Writes job (all fields but file and message set) to path. Throws ImageError "cannot open: <strerror>" or
// "write failed: <detail>"; a partly written file is removed.
inline void writePngFile(const std::string& path, PngWriteJob job) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) throw ImageError(std::string("cannot open: ") + std::strerror(errno));
  job.file = file;
  job.message[0] = '\0';
  const bool ok = encodePng(&job);
  closeWrittenFile(file, ok, ok ? std::string() : std::string(job.message), path);
}

}  // namespace quatview::png_internal
