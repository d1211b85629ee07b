// Internal to quatview_image (image.cpp, float_image.cpp): the libpng and stdio plumbing both PNG
// readers and writers share, so 8-bit and 16-bit files get the same checks, messages and settings.
#pragma once

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/files.h"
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

// Opens an image input through openRegularFileStream: a regular file only (a FIFO, device or directory
// is refused before it is opened, so it never blocks). Throws ImageError "cannot open: <reason>".
inline FilePtr openInput(const std::string& path) {
  try {
    return FilePtr(openRegularFileStream(path));
  } catch (const InputError& e) {
    throw ImageError(e.reason());
  }
}

// Opens path for reading (openInput), checks the 8-byte PNG signature and rewinds to the start. Checks the
// signature itself because libpng's messages do not separate "not a PNG" from "truncated PNG". Throws
// ImageError "cannot open: <reason>", "not a PNG file" or "corrupt PNG: unexpected end of file".
inline FilePtr openPng(const std::string& path) {
  FilePtr file = openInput(path);
  png_byte signature[8];
  const std::size_t got = std::fread(signature, 1, sizeof signature, file.get());
  if (got < sizeof signature && std::ferror(file.get())) {
    throw ImageError(std::string("read failed: ") + std::strerror(errno));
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
inline void requireReadableSize(std::uint64_t width, std::uint64_t height) {
  if (width > static_cast<std::uint64_t>(kMaxImageDimension) ||
      height > static_cast<std::uint64_t>(kMaxImageDimension)) {
    throw ImageError("image too large: " + std::to_string(width) + "x" + std::to_string(height) + " (limit " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
}

// Throws ImageError "image too large: WxH decodes to N bytes, more than the limit of M (--max-image-bytes)"
// when width*height*bytesPerPixel (what the reader will allocate) is over maxBytes; call it before
// allocating, so a small file declaring a huge image (a zlib bomb) costs at most the budget.
inline void requireWithinBudget(std::uint64_t width, std::uint64_t height, std::uint64_t bytesPerPixel,
                                std::uint64_t maxBytes) {
  const std::uint64_t bytes = width * height * bytesPerPixel;  // each side <= 16384 (checked first): no overflow
  if (bytes > maxBytes) {
    throw ImageError("image too large: " + std::to_string(width) + "x" + std::to_string(height) + " decodes to " +
                     std::to_string(bytes) + " bytes, more than the limit of " + std::to_string(maxBytes) +
                     " (--max-image-bytes)");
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

// Flushes an output written into an AtomicFile's stream and renames it over the target. A write that
// failed (a full disk shows here at the latest) throws ImageError("write failed: <strerror>"), and the
// AtomicFile's destructor removes the temporary: the previous target is kept as it was.
inline void commitOutput(AtomicFile& file) {
  if (std::fflush(file.stream()) != 0 || std::ferror(file.stream()) != 0) {
    throw ImageError(std::string("write failed: ") + std::strerror(errno != 0 ? errno : EIO));
  }
  file.commit();  // SystemError (with the path) if closing or renaming fails
}

// Writes job (all fields but file and message set) to path through an AtomicFile: a temporary beside the
// target, renamed over it only when complete. Throws InputError when the target exists and is not a
// regular file or its folder does not exist (AtomicFile), ImageError "write failed: <detail>", or
// SystemError when the temporary cannot be made or renamed; on every failure the target is untouched.
inline void writePngFile(const std::string& path, PngWriteJob job) {
  AtomicFile file(path);
  job.file = file.stream();
  job.message[0] = '\0';
  errno = 0;
  if (!encodePng(&job)) throw ImageError(std::string("write failed: ") + job.message);
  commitOutput(file);
}

// Encodes job (all fields but file and message set) into memory: the whole PNG, or ImageError "encode
// failed: <detail>" and nothing (for standard output, which cannot be renamed into place: complete or not
// at all).
inline std::string encodePngBytes(PngWriteJob job) {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* memory = open_memstream(&data, &size);
  if (memory == nullptr) throw ImageError(std::string("encode failed: ") + std::strerror(errno));
  job.file = memory;
  job.message[0] = '\0';
  const bool encoded = encodePng(&job);
  const bool closed = std::fclose(memory) == 0;  // sets data and size
  std::string bytes = encoded && closed ? std::string(data, size) : std::string();
  std::free(data);  // open_memstream's buffer is malloc'd
  if (!encoded) throw ImageError(std::string("encode failed: ") + job.message);
  if (!closed) throw ImageError("encode failed: out of memory");
  return bytes;
}

}  // namespace quatview::png_internal
