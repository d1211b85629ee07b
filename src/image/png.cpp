#include "image/png.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "image/file_internal.h"

namespace quatview {

namespace {

using image_files::FilePtr;
using image_files::requireConsistent;
using image_files::requireWritableSize;

// Speed matters more than size: level 1 with the Up filter measured ~2x faster than libpng's default
// (level 6, adaptive filters) at ~25% more bytes on rendered frames.
constexpr int kZlibLevel = 1;
constexpr int kPngFilters = PNG_FILTER_UP;

// ---- Writing ----

// State shared with the libpng write callbacks. It must stay trivially destructible: libpng reports errors
// by longjmp-ing back into encodeRows, which skips destructors of everything in between.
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

// Encodes job->rows into job->file; on failure returns false with job->message set. C-style on purpose:
// nothing with a destructor may live in this frame or the callbacks, because of setjmp/longjmp.
bool encodeRows(PngWriteJob* job) {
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

// Writes job (all fields but file and message set) to path through an AtomicFile: a temporary beside the
// target, renamed over it only when complete. Throws InputError when the target exists and is not a
// regular file or its folder does not exist (AtomicFile), ImageError "write failed: <detail>", or
// SystemError when the temporary cannot be made or renamed; on every failure the target is untouched.
void writePngFile(const std::string& path, PngWriteJob job) {
  AtomicFile file(path);
  job.file = file.stream();
  job.message[0] = '\0';
  errno = 0;
  if (!encodeRows(&job)) throw ImageError(std::string("write failed: ") + job.message);
  image_files::commitOutput(file);
}

// Encodes job (all fields but file and message set) into memory: the whole PNG, or ImageError "encode
// failed: <detail>" and nothing (for standard output, which cannot be renamed into place: complete or not
// at all).
std::string encodePngBytes(PngWriteJob job) {
  char* data = nullptr;
  std::size_t size = 0;
  std::FILE* memory = open_memstream(&data, &size);
  if (memory == nullptr) throw ImageError(std::string("encode failed: ") + std::strerror(errno));
  job.file = memory;
  job.message[0] = '\0';
  const bool encoded = encodeRows(&job);
  const bool closed = std::fclose(memory) == 0;  // sets data and size
  std::string bytes = encoded && closed ? std::string(data, size) : std::string();
  std::free(data);  // open_memstream's buffer is malloc'd
  if (!encoded) throw ImageError(std::string("encode failed: ") + job.message);
  if (!closed) throw ImageError("encode failed: out of memory");
  return bytes;
}

// The PNG of an RGBA8 image: checked, rows straight from the image.
PngWriteJob rgbaJob(const Image& image) {
  requireWritableSize(image.width, image.height, "PNG");
  requireConsistent(image);
  const auto width = static_cast<png_uint_32>(image.width);
  return {nullptr,
          image.rgba.data(),
          width,
          static_cast<png_uint_32>(image.height),
          8,
          PNG_COLOR_TYPE_RGB_ALPHA,
          static_cast<std::size_t>(width) * 4,
          {}};
}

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

// A 16-bit PNG's rows (big-endian samples) and the job that writes them; the job points into `rows`
// (moving a vector keeps its buffer).
struct Png16 {
  std::vector<std::uint8_t> rows;
  PngWriteJob job;
};

Png16 png16(const FloatImage& image) {
  requireConsistent(image);
  requireWritableSize(image.width, image.height, "PNG");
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

// ---- Reading ----

// libpng's stdio reader says "Read Error" for any short read; name the common cause instead. `file` is
// the stdio source, or nullptr for bytes in memory.
ImageError corruptPng(const char* message, std::FILE* file) {
  if (file != nullptr && std::feof(file)) return ImageError("corrupt PNG: unexpected end of file");
  const char* detail = message[0] != '\0' ? message : "unknown libpng error";
  return ImageError(std::string("corrupt PNG: ") + detail);
}

// The PNG signature of the first `got` bytes of a file or buffer (checked here because libpng's messages
// do not separate "not a PNG" from "truncated PNG"): ImageError "not a PNG file" or "corrupt PNG:
// unexpected end of file".
void requireSignature(const png_byte* bytes, std::size_t got) {
  if (got == 0 || png_sig_cmp(bytes, 0, got) != 0) throw ImageError("not a PNG file");
  if (got < 8) throw ImageError("corrupt PNG: unexpected end of file");
}

// The RGBA8 decode of a file and of bytes in memory, once png_image_begin_read_* has read the header:
// the size against the limits before allocating, then the pixels straight into `out`.
void finishRgba8(png_image& png, std::FILE* file, std::uint64_t maxBytes, std::vector<unsigned char>& out) {
  image_files::requireReadableSize(png.width, png.height);               // before allocating
  image_files::requireWithinBudget(png.width, png.height, 4, maxBytes);  // the RGBA8 result
  png.format = PNG_FORMAT_RGBA;
  // Untagged 16-bit files are otherwise assumed linear and gamma-encoded on the way to 8 bits; treat them
  // like 8-bit files (sRGB) so 0x8080 reads as 128, not 188.
  png.flags |= PNG_IMAGE_FLAG_16BIT_sRGB;
  out.resize(static_cast<std::size_t>(png.width) * png.height * 4);
  if (png_image_finish_read(&png, nullptr, out.data(), 0, nullptr) == 0) throw corruptPng(png.message, file);
}

// Opens path for reading (openInput), checks the 8-byte PNG signature and rewinds to the start. Checks the
// signature itself because libpng's messages do not separate "not a PNG" from "truncated PNG". Throws
// ImageError "cannot open: <reason>", "not a PNG file" or "corrupt PNG: unexpected end of file".
FilePtr openPng(const std::string& path) {
  FilePtr file = image_files::openInput(path);
  png_byte signature[8];
  const std::size_t got = std::fread(signature, 1, sizeof signature, file.get());
  if (got < sizeof signature && std::ferror(file.get())) {
    throw ImageError(std::string("read failed: ") + std::strerror(errno));
  }
  requireSignature(signature, got);
  if (std::fseek(file.get(), 0, SEEK_SET) != 0) {
    throw ImageError(std::string("cannot open: ") + std::strerror(errno));
  }
  return file;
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
// encodeRows: each sets its own setjmp target, and nothing with a destructor lives in their frames.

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

void writePng(const std::string& path, const Image& image) { writePngFile(path, rgbaJob(image)); }

std::string encodePng(const Image& image) { return encodePngBytes(rgbaJob(image)); }

void writePng16(const std::string& path, const FloatImage& image) {
  const Png16 png = png16(image);
  writePngFile(path, png.job);
}

std::string encodePng16(const FloatImage& image) {
  const Png16 png = png16(image);
  return encodePngBytes(png.job);
}

Image readPng(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = openPng(path);
  PngImageGuard guard;
  if (png_image_begin_read_from_stdio(&guard.image, file.get()) == 0) throw corruptPng(guard.image.message, file.get());
  Image image;
  finishRgba8(guard.image, file.get(), maxBytes, image.rgba);
  image.width = static_cast<int>(guard.image.width);
  image.height = static_cast<int>(guard.image.height);
  return image;
}

void decodePngRgba8(const unsigned char* bytes, std::size_t size, std::uint64_t maxBytes, int& width, int& height,
                    std::vector<unsigned char>& out) {
  requireSignature(bytes, std::min<std::size_t>(size, 8));
  PngImageGuard guard;
  if (png_image_begin_read_from_memory(&guard.image, bytes, size) == 0) throw corruptPng(guard.image.message, nullptr);
  finishRgba8(guard.image, nullptr, maxBytes, out);
  width = static_cast<int>(guard.image.width);
  height = static_cast<int>(guard.image.height);
}

FloatImage readPngFloat(const std::string& path, std::uint64_t maxBytes) {
  FilePtr file = openPng(path);
  PngReader reader;
  PngReadJob& job = reader.job;
  job.file = file.get();
  if (!beginPngRead(&job)) throw corruptPng(job.message, job.file);
  const png_uint_32 width = png_get_image_width(job.png, job.info);
  const png_uint_32 height = png_get_image_height(job.png, job.info);
  image_files::requireReadableSize(width, height);  // before allocating

  int passes = 1;
  if (!setPngTransforms(&job, &passes)) throw corruptPng(job.message, job.file);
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
  image_files::requireWithinBudget(width, height, perPixel, maxBytes);

  FloatImage image(static_cast<int>(width), static_cast<int>(height), channels);
  if (passes == 1) {  // one row buffer suffices
    std::vector<png_byte> row(rowBytes);
    png_bytep rowPointer = row.data();
    for (int y = 0; y < image.height; ++y) {
      if (!readPngRows(&job, &rowPointer, 1)) throw corruptPng(job.message, job.file);
      convertRow(row.data(), samples, bitDepth, image.pixel(0, y));
    }
  } else {  // Adam7 fills every row over 7 passes, so it needs the whole image
    std::vector<png_byte> pixels(rowBytes * height);
    std::vector<png_bytep> rowPointers(height);
    for (png_uint_32 y = 0; y < height; ++y) rowPointers[y] = pixels.data() + y * rowBytes;
    for (int pass = 0; pass < passes; ++pass) {
      if (!readPngRows(&job, rowPointers.data(), height)) throw corruptPng(job.message, job.file);
    }
    for (int y = 0; y < image.height; ++y) {
      convertRow(rowPointers[static_cast<std::size_t>(y)], samples, bitDepth, image.pixel(0, y));
    }
  }
  if (!endPngRead(&job)) throw corruptPng(job.message, job.file);
  return image;
}

}  // namespace quatview
