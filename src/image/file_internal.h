// Internal to quatview_image (png.cpp, pfm.cpp): the file plumbing every reader and writer of an image
// file shares, so PNG and PFM files get the same checks and messages.
#pragma once

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "image/float_image.h"
#include "image/image.h"

namespace quatview::image_files {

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

// Image and FloatImage are plain structs, so callers can break the size/buffer invariant; the writers fail
// loudly (ImageError "invalid image: ...") rather than overrun.
inline void requireConsistent(const Image& image) {
  if (image.width < 0 || image.height < 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4) {
    throw ImageError("invalid image: " + std::to_string(image.rgba.size()) + " bytes for " +
                     sizeText(image.width, image.height) + " RGBA");
  }
}

inline void requireConsistent(const FloatImage& image) {
  if (image.channels < 1 || image.channels > 4) {
    throw ImageError("invalid image: " + std::to_string(image.channels) + " channels (need 1-4)");
  }
  if (image.width < 0 || image.height < 0 ||
      image.data.size() != static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                               static_cast<std::size_t>(image.channels)) {
    throw ImageError("invalid image: " + std::to_string(image.data.size()) + " floats for " +
                     sizeText(image.width, image.height) + " with " + std::to_string(image.channels) + " channels");
  }
}

// Every writer takes 1x1 to 16384x16384, what the readers accept; `format` names the file ("PNG", "PFM").
inline void requireWritableSize(int width, int height, const char* format) {
  if (width <= 0 || height <= 0 || width > kMaxImageDimension || height > kMaxImageDimension) {
    throw ImageError("invalid image: size " + sizeText(width, height) + " (" + format + " needs 1x1 to " +
                     sizeText(kMaxImageDimension, kMaxImageDimension) + ")");
  }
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

}  // namespace quatview::image_files
