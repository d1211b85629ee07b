// Unit tests for quatview_image: PNG I/O, flipRows and image comparison.
#include <gtest/gtest.h>
#include <png.h>

#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/error.h"
#include "image/compare.h"
#include "image/image_sink.h"
#include "image/pfm.h"
#include "image/png.h"
#include "image/png_write_queue.h"
#include "test_files.h"

namespace quatview {
namespace {

using test::Bytes;
using test::fileExists;
using test::readFile;
using test::writeFile;

std::string outputPath(const std::string& suffix) { return test::outputPath("image_test", suffix); }

// Writes a PNG in any colour type / bit depth with libpng directly (rows already packed as PNG stores
// them, big-endian for 16-bit). libpng aborts on error here, which is acceptable in a test helper.
void writeRawPng(const std::string& path, int width, int height, int bitDepth, int colorType, const Bytes& packedRows,
                 const std::function<void(png_structp, png_infop)>& extraChunks = {}) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bitDepth, colorType,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (extraChunks) extraChunks(png, info);
  png_write_info(png, info);
  const std::size_t rowBytes = packedRows.size() / static_cast<std::size_t>(height);
  for (int y = 0; y < height; ++y) png_write_row(png, packedRows.data() + static_cast<std::size_t>(y) * rowBytes);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

// A deterministic pattern where every byte of every pixel differs, alpha included (0 and 255 occur).
Image makePattern(int width, int height) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = static_cast<std::uint8_t>((i * 37 + i / 7) & 0xff);
  }
  image.rgba[3] = 0;                               // transparent, RGB kept (straight alpha)
  if (image.rgba.size() > 7) image.rgba[7] = 255;  // opaque
  return image;
}

// Deterministic pseudo-random bytes (Knuth multiplicative hash), so the PNG is large and poorly compressible.
Image makeNoise(int width, int height) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    image.rgba[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
  }
  return image;
}

Image makeUniform(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = r;
    image.rgba[i + 1] = g;
    image.rgba[i + 2] = b;
    image.rgba[i + 3] = a;
  }
  return image;
}

std::string readErrorWithBudget(const std::string& path, std::uint64_t maxBytes) {
  try {
    readPng(path, maxBytes);
  } catch (const ImageError& e) {
    return e.what();
  }
  return "(no exception)";
}

std::string readError(const std::string& path) { return readErrorWithBudget(path, kDefaultMaxImageBytes); }

// The file's PNG decoded twice, by readPng and from its bytes in memory (decodePngRgba8, the textures'
// path): one reader, so the two must agree to the byte.
Image readBoth(const std::string& path) {
  Image image = readPng(path);
  const Bytes bytes = readFile(path);
  Image fromMemory;
  decodePngRgba8(bytes.data(), bytes.size(), kDefaultMaxImageBytes, fromMemory.width, fromMemory.height,
                 fromMemory.rgba);
  EXPECT_EQ(fromMemory.width, image.width) << path;
  EXPECT_EQ(fromMemory.height, image.height) << path;
  EXPECT_EQ(fromMemory.rgba, image.rgba) << path;
  return image;
}

// decodePngRgba8's error; `allocated` tells whether it had sized its output by then.
std::string memoryError(const Bytes& bytes, std::uint64_t maxBytes = kDefaultMaxImageBytes, bool* allocated = nullptr) {
  int width = 0, height = 0;
  std::vector<unsigned char> out;
  try {
    decodePngRgba8(bytes.data(), bytes.size(), maxBytes, width, height, out);
  } catch (const ImageError& e) {
    if (allocated) *allocated = !out.empty();
    return e.what();
  }
  return "(no exception)";
}

Bytes px(const Image& image, int x, int y) { return Bytes(image.pixel(x, y), image.pixel(x, y) + 4); }

// ---- Image ----

TEST(ImageTest, ConstructorZeroFillsAndPixelAddressesRowMajor) {
  Image image(5, 3);
  EXPECT_EQ(image.width, 5);
  EXPECT_EQ(image.height, 3);
  ASSERT_EQ(image.rgba.size(), 5u * 3u * 4u);
  for (std::uint8_t b : image.rgba) EXPECT_EQ(b, 0);
  EXPECT_EQ(image.pixel(0, 0), image.rgba.data());
  EXPECT_EQ(image.pixel(4, 2), image.rgba.data() + std::ptrdiff_t{2 * 5 + 4} * 4);
  const Image& constImage = image;
  EXPECT_EQ(constImage.pixel(1, 1), image.rgba.data() + std::ptrdiff_t{1 * 5 + 1} * 4);
}

TEST(ImageTest, FlipRowsReversesRowsAndKeepsMiddleRow) {
  Image image = makePattern(3, 5);  // odd height: the middle row stays put
  const Image original = image;
  flipRows(image);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 3; ++x) EXPECT_EQ(px(image, x, y), px(original, x, 4 - y)) << x << "," << y;
  }
  Image even = makePattern(2, 4);
  const Image evenOriginal = even;
  flipRows(even);
  EXPECT_EQ(px(even, 1, 0), px(evenOriginal, 1, 3));
  EXPECT_EQ(px(even, 0, 1), px(evenOriginal, 0, 2));
  flipRows(even);
  EXPECT_EQ(even.rgba, evenOriginal.rgba);  // flipping twice is the identity
}

// ---- writePng / readPng ----

TEST(PngTest, RoundTripPreservesEveryByteAtOddSizes) {
  const int sizes[][2] = {{7, 3}, {1, 1}, {3, 7}, {13, 1}, {1, 5}};
  for (const auto& size : sizes) {
    const Image image = makePattern(size[0], size[1]);
    const std::string path = outputPath(std::to_string(size[0]) + "x" + std::to_string(size[1]) + ".png");
    writePng(path, image);
    const Image back = readPng(path);
    EXPECT_EQ(back.width, size[0]);
    EXPECT_EQ(back.height, size[1]);
    EXPECT_EQ(back.rgba, image.rgba) << size[0] << "x" << size[1];
  }
}

TEST(PngTest, WriteIsDeterministicWithOnlyCriticalChunks) {
  const Image image = makePattern(31, 17);
  writePng(outputPath("a.png"), image);
  writePng(outputPath("b.png"), image);
  const Bytes a = readFile(outputPath("a.png"));
  const Bytes b = readFile(outputPath("b.png"));
  ASSERT_GT(a.size(), 8u);
  EXPECT_EQ(a, b);

  // Walk the chunks: no tIME/tEXt/gAMA..., so identical pixels always give identical files.
  std::vector<std::string> types;
  for (std::size_t at = 8; at + 8 <= a.size();) {
    const std::size_t length = (std::size_t{a[at]} << 24) | (std::size_t{a[at + 1]} << 16) |
                               (std::size_t{a[at + 2]} << 8) | std::size_t{a[at + 3]};
    types.emplace_back(reinterpret_cast<const char*>(&a[at + 4]), 4);
    at += 12 + length;
  }
  ASSERT_GE(types.size(), 3u);
  EXPECT_EQ(types.front(), "IHDR");
  EXPECT_EQ(types.back(), "IEND");
  for (std::size_t i = 1; i + 1 < types.size(); ++i) EXPECT_EQ(types[i], "IDAT");
  EXPECT_EQ(a[8 + 8 + 8], 8);  // IHDR bit depth
  EXPECT_EQ(a[8 + 8 + 9], 6);  // IHDR colour type: RGBA
}

TEST(PngTest, ReadsGrayAndGrayAlphaAsRgba) {
  writeRawPng(outputPath("gray8.png"), 3, 1, 8, PNG_COLOR_TYPE_GRAY, {0, 128, 255});
  Image image = readBoth(outputPath("gray8.png"));
  ASSERT_EQ(image.width, 3);
  EXPECT_EQ(image.rgba, (Bytes{0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255}));

  writeRawPng(outputPath("gray4.png"), 4, 1, 4, PNG_COLOR_TYPE_GRAY, {0x8F, 0x30});  // 4-bit: x * 17
  image = readBoth(outputPath("gray4.png"));
  EXPECT_EQ(image.rgba, (Bytes{136, 136, 136, 255, 255, 255, 255, 255, 51, 51, 51, 255, 0, 0, 0, 255}));

  writeRawPng(outputPath("gray1.png"), 3, 1, 1, PNG_COLOR_TYPE_GRAY, {0xA0});  // bits 1 0 1
  image = readBoth(outputPath("gray1.png"));
  EXPECT_EQ(image.rgba, (Bytes{255, 255, 255, 255, 0, 0, 0, 255, 255, 255, 255, 255}));

  writeRawPng(outputPath("grayalpha.png"), 2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, {200, 1, 100, 128});
  image = readBoth(outputPath("grayalpha.png"));
  EXPECT_EQ(image.rgba, (Bytes{200, 200, 200, 1, 100, 100, 100, 128}));
}

TEST(PngTest, ReadsRgbAndRgbTransparencyKeyAsRgba) {
  writeRawPng(outputPath("rgb.png"), 2, 2, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 40, 50, 60, 200, 150, 100, 255, 0, 7});
  Image image = readBoth(outputPath("rgb.png"));
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.rgba, (Bytes{1, 2, 3, 255, 40, 50, 60, 255, 200, 150, 100, 255, 255, 0, 7, 255}));

  // A tRNS colour key becomes alpha 0 for exactly that colour.
  writeRawPng(outputPath("rgbkey.png"), 2, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 4, 5, 6},
              [](png_structp p, png_infop i) {
                png_color_16 key{};
                key.red = 1;
                key.green = 2;
                key.blue = 3;
                png_set_tRNS(p, i, nullptr, 0, &key);
              });
  image = readBoth(outputPath("rgbkey.png"));
  EXPECT_EQ(image.rgba, (Bytes{1, 2, 3, 0, 4, 5, 6, 255}));
}

TEST(PngTest, ReadsPaletteWithTransparencyAsRgba) {
  writeRawPng(outputPath("palette8.png"), 3, 1, 8, PNG_COLOR_TYPE_PALETTE, {2, 0, 1}, [](png_structp p, png_infop i) {
    png_color palette[3] = {{10, 20, 30}, {200, 150, 100}, {255, 0, 128}};
    png_set_PLTE(p, i, palette, 3);
    png_byte alpha[2] = {255, 77};  // entries past the tRNS list are opaque
    png_set_tRNS(p, i, alpha, 2, nullptr);
  });
  Image image = readBoth(outputPath("palette8.png"));
  EXPECT_EQ(image.rgba, (Bytes{255, 0, 128, 255, 10, 20, 30, 255, 200, 150, 100, 77}));

  writeRawPng(outputPath("palette2.png"), 4, 1, 2, PNG_COLOR_TYPE_PALETTE, {0x1B}, [](png_structp p, png_infop i) {
    png_color palette[4] = {{10, 20, 30}, {200, 150, 100}, {255, 0, 128}, {1, 2, 3}};
    png_set_PLTE(p, i, palette, 4);
  });
  image = readBoth(outputPath("palette2.png"));  // indices 0 1 2 3
  EXPECT_EQ(image.rgba, (Bytes{10, 20, 30, 255, 200, 150, 100, 255, 255, 0, 128, 255, 1, 2, 3, 255}));
}

TEST(PngTest, Reads16BitByScalingWithoutGammaChange) {
  // 0xC8C8 / 257 = 200 exactly; an untagged 16-bit file must not be treated as linear light.
  writeRawPng(outputPath("rgba16.png"), 2, 1, 16, PNG_COLOR_TYPE_RGB_ALPHA,
              {0xC8, 0xC8, 0x80, 0x80, 0x10, 0x10, 0x01, 0x01, 0x80, 0x80, 0x40, 0x40, 0x20, 0x20, 0xFF, 0xFF});
  Image image = readBoth(outputPath("rgba16.png"));
  EXPECT_EQ(image.rgba, (Bytes{200, 128, 16, 1, 128, 64, 32, 255}));

  writeRawPng(outputPath("gray16.png"), 3, 1, 16, PNG_COLOR_TYPE_GRAY, {0x80, 0x80, 0x00, 0x00, 0xFF, 0xFF});
  image = readBoth(outputPath("gray16.png"));
  EXPECT_EQ(image.rgba, (Bytes{128, 128, 128, 255, 0, 0, 0, 255, 255, 255, 255, 255}));

  writeRawPng(outputPath("rgb16.png"), 1, 1, 16, PNG_COLOR_TYPE_RGB, {0x40, 0x40, 0x00, 0x00, 0xFF, 0xFF});
  image = readBoth(outputPath("rgb16.png"));
  EXPECT_EQ(image.rgba, (Bytes{64, 0, 255, 255}));
}

TEST(PngTest, MissingFileThrowsCannotOpen) {
  EXPECT_EQ(readError(outputPath("does_not_exist.png")), "cannot open: No such file or directory");
  EXPECT_EQ(readError(std::string(QUATVIEW_TEST_OUTPUT_DIR)), "cannot open: a directory");
}

TEST(PngTest, NonPngFileThrowsNotAPng) {
  writeFile(outputPath("text.png"), Bytes{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  EXPECT_EQ(readError(outputPath("text.png")), "not a PNG file");
  writeFile(outputPath("empty.png"), Bytes{});
  EXPECT_EQ(readError(outputPath("empty.png")), "not a PNG file");
}

TEST(PngTest, TruncatedPngThrowsCorrupt) {
  const Image image = makeNoise(64, 64);
  writePng(outputPath("full.png"), image);
  const Bytes full = readFile(outputPath("full.png"));
  ASSERT_GT(full.size(), 1000u);

  const std::size_t cuts[] = {full.size() / 2, 30, 4};  // in IDAT, in IHDR, in the signature
  for (std::size_t cut : cuts) {
    writeFile(outputPath("cut.png"), Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
    EXPECT_EQ(readError(outputPath("cut.png")), "corrupt PNG: unexpected end of file") << "cut at " << cut;
  }
}

TEST(PngTest, CorruptDataThrowsCorruptWithLibpngMessage) {
  writePng(outputPath("good.png"), makePattern(16, 16));
  test::expectCorruptPngErrors(readFile(outputPath("good.png")), outputPath(""),
                               [](const std::string& path) { return readError(path); });
}

TEST(PngTest, OversizedDimensionsAreRejectedBeforeDecoding) {
  // 16385 x 1 is a valid, tiny PNG, but over the limit; larger claims are rejected the same way.
  writeRawPng(outputPath("wide.png"), kMaxImageDimension + 1, 1, 1, PNG_COLOR_TYPE_GRAY, Bytes(2049, 0));
  EXPECT_EQ(readError(outputPath("wide.png")), "image too large: 16385x1 (limit 16384x16384)");
}

TEST(PngTest, WriteRejectsBadTargetsAndInvalidImages) {
  try {
    writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/no_such_dir/out.png", makePattern(2, 2));
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "cannot write: No such file or directory (its folder does not exist)");
  }
  try {
    writePng(outputPath("empty.png"), Image());
    ADD_FAILURE() << "no exception";
  } catch (const ImageError& e) {
    EXPECT_STREQ(e.what(), "invalid image: size 0x0 (PNG needs 1x1 to 16384x16384)");
  }
  Image inconsistent(2, 2);
  inconsistent.rgba.pop_back();
  EXPECT_THROW(writePng(outputPath("inconsistent.png"), inconsistent), ImageError);
  EXPECT_FALSE(fileExists(outputPath("empty.png")));
  EXPECT_FALSE(fileExists(outputPath("inconsistent.png")));
}

// Entries of the test output folder whose names start with `prefix` (temporaries are ".NAME.XXXXXX").
std::vector<std::string> entriesStartingWith(const std::string& prefix) {
  std::vector<std::string> names;
  DIR* dir = opendir(QUATVIEW_TEST_OUTPUT_DIR);
  if (!dir) return names;
  while (const dirent* entry = readdir(dir))
    if (std::string(entry->d_name).rfind(prefix, 0) == 0) names.emplace_back(entry->d_name);
  closedir(dir);
  return names;
}

TEST(PngTest, ReadBudgetIsCheckedBeforeDecoding) {
  writePng(outputPath("budget.png"), makePattern(64, 32));
  EXPECT_EQ(readPng(outputPath("budget.png"), std::uint64_t{64} * 32 * 4).width, 64);  // exactly the budget: read
  EXPECT_EQ(readErrorWithBudget(outputPath("budget.png"), std::uint64_t{64} * 32 * 4 - 1),
            "image too large: 64x32 decodes to 8192 bytes, more than the limit of 8191 (--max-image-bytes)");
}

TEST(PngTest, NonRegularInputsAreRefusedWithoutBlocking) {
  const std::string fifo = outputPath("fifo.png");
  ::unlink(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(readError(fifo), "cannot open: a FIFO");  // returns: opening a FIFO would block for a writer
  EXPECT_EQ(readError("/dev/zero"), "cannot open: a character device");
  ::unlink(fifo.c_str());
}

TEST(PngTest, NonRegularTargetsAreRefusedAndKept) {
  const std::string fifo = outputPath("fifo_target.png");
  ::unlink(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& target : {fifo, std::string(QUATVIEW_TEST_OUTPUT_DIR), std::string("/dev/full")}) {
    try {
      writePng(target, makePattern(2, 2));
      ADD_FAILURE() << target << ": no exception";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path(), target);
      EXPECT_NE(e.reason().find("cannot write: it exists and is a"), std::string::npos) << e.reason();
    }
  }
  struct stat status {};
  ASSERT_EQ(::lstat(fifo.c_str(), &status), 0);
  EXPECT_TRUE(S_ISFIFO(status.st_mode));
  ASSERT_EQ(::lstat("/dev/full", &status), 0);
  EXPECT_TRUE(S_ISCHR(status.st_mode));
  ::unlink(fifo.c_str());
}

TEST(PngTest, FailedWriteKeepsThePreviousFile) {
  // A 250-byte name is a valid target, but its temporary ".NAME.XXXXXX" is too long to make: a failure
  // of the system (also as root, whom a read-only folder would not stop); the old file stays.
  const std::string target = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/" + std::string(246, 'k') + ".png";
  const Bytes before = {'o', 'l', 'd'};
  writeFile(target, before);  // not through writePng, which cannot write this name at all
  try {
    writePng(target, makePattern(4, 4));
    ADD_FAILURE() << "no exception";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find(": cannot write: File name too long"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(target), before);
  ::unlink(target.c_str());
}

TEST(PngTest, WriteErrorMidFileThrowsAndRemovesThePartialFile) {
  // Make the kernel refuse writes past 1000 bytes (EFBIG instead of SIGXFSZ), then restore the limits.
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 1000;
  void (*savedHandler)(int) = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const Image noisy = makeNoise(64, 64);  // compresses poorly: ~16 KB
  std::string message = "(no exception)";
  try {
    writePng(outputPath("big.png"), noisy);
  } catch (const ImageError& e) {
    message = e.what();
  }
  // Again over an existing file: it is kept as it was.
  setrlimit(RLIMIT_FSIZE, &saved);
  writePng(outputPath("kept.png"), makePattern(2, 2));
  const Bytes before = readFile(outputPath("kept.png"));
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string again = "(no exception)";
  try {
    writePng(outputPath("kept.png"), noisy);
  } catch (const ImageError& e) {
    again = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, savedHandler);
  EXPECT_EQ(message, "write failed: File too large");
  EXPECT_FALSE(fileExists(outputPath("big.png")));
  EXPECT_EQ(again, "write failed: File too large");
  EXPECT_EQ(readFile(outputPath("kept.png")), before);
  const std::size_t folder = std::string(QUATVIEW_TEST_OUTPUT_DIR).size() + 1;
  for (const char* name : {"kept.png", "big.png"})
    EXPECT_TRUE(entriesStartingWith("." + outputPath(name).substr(folder) + ".").empty()) << "a temporary was left";
}

TEST(PngTest, MemoryDecodeChecksTheSignatureAndTheBudgetFirst) {
  writePng(outputPath("memory.png"), makePattern(64, 32));
  const Bytes png = readFile(outputPath("memory.png"));
  EXPECT_EQ(memoryError(png, std::uint64_t{64} * 32 * 4), "(no exception)");  // exactly the budget: decoded
  bool allocated = true;
  EXPECT_EQ(memoryError(png, std::uint64_t{64} * 32 * 4 - 1, &allocated),
            "image too large: 64x32 decodes to 8192 bytes, more than the limit of 8191 (--max-image-bytes)");
  EXPECT_FALSE(allocated) << "the output was sized before the budget was checked";
  EXPECT_EQ(memoryError(Bytes{'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd'}), "not a PNG file");
  EXPECT_EQ(memoryError(Bytes{}), "not a PNG file");
  EXPECT_EQ(memoryError(Bytes(png.begin(), png.begin() + 4)), "corrupt PNG: unexpected end of file");
  EXPECT_EQ(memoryError(Bytes(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(png.size() / 2)))
                .rfind("corrupt PNG: ", 0),
            0u);
}

// ---- The image sink ----

TEST(ImageSinkTest, FormatFollowsTheExtension) {
  EXPECT_EQ(imageFormat("a.pfm"), ImageFormat::Pfm);
  EXPECT_EQ(imageFormat("dir.png/A.PFM"), ImageFormat::Pfm);
  EXPECT_EQ(imageFormat(".pfm"), ImageFormat::Pfm);
  EXPECT_EQ(imageFormat("a.png"), ImageFormat::Png);
  EXPECT_EQ(imageFormat("pfm"), ImageFormat::Png);
  EXPECT_EQ(imageFormat("a.pfm.png"), ImageFormat::Png);
  EXPECT_EQ(imageFormat("-"), ImageFormat::Png);
}

// Each path gets the bytes of its format's writer: the sink chooses, it does not encode differently.
TEST(ImageSinkTest, WritesTheFormatOfThePath) {
  const Image rgba = makePattern(5, 3);
  writeImage(outputPath("sink8.png"), rgba);
  writePng(outputPath("direct8.png"), rgba);
  EXPECT_EQ(readFile(outputPath("sink8.png")), readFile(outputPath("direct8.png")));

  FloatImage rgb(4, 2, 3);
  for (std::size_t i = 0; i < rgb.data.size(); ++i) rgb.data[i] = static_cast<float>(i) / 23.0f;
  writeImage(outputPath("sink.pfm"), rgb);
  writePfm(outputPath("direct.pfm"), rgb);
  EXPECT_EQ(readFile(outputPath("sink.pfm")), readFile(outputPath("direct.pfm")));
  writeImage(outputPath("sink16.png"), rgb);
  writePng16(outputPath("direct16.png"), rgb);
  EXPECT_EQ(readFile(outputPath("sink16.png")), readFile(outputPath("direct16.png")));
  EXPECT_THROW(writeImage(outputPath("four.pfm"), FloatImage(2, 2, 4)), std::invalid_argument);
}

// An encoder's failure is the system's, with the path: "PATH: cannot write: <reason>"; a target that is
// not a regular file stays the input's error (InputError), as AtomicFile reports it.
TEST(ImageSinkTest, FailuresNameThePath) {
  const std::string empty = outputPath("sink_empty.png");
  try {
    writeImage(empty, Image());
    ADD_FAILURE() << "no exception";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), empty + ": cannot write: invalid image: size 0x0 (PNG needs 1x1 to 16384x16384)");
  }
  const std::string pfm = outputPath("sink_empty.pfm");
  try {
    writeImage(pfm, FloatImage(0, 0, 1));
    ADD_FAILURE() << "no exception";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), pfm + ": cannot write: invalid image: size 0x0 (PFM needs 1x1 to 16384x16384)");
  }
  EXPECT_THROW(writeImage(std::string(QUATVIEW_TEST_OUTPUT_DIR), makePattern(2, 2)), InputError);
  EXPECT_FALSE(fileExists(empty));
  EXPECT_FALSE(fileExists(pfm));
}

TEST(ImageSinkTest, TheQueueReportsFailuresAsTheSinkDoes) {
  PngWriteQueue queue(1);
  const std::string good = outputPath("queued.png"), bad = outputPath("queued_empty.png");
  queue.push(good, makePattern(3, 3), "first", 7);
  queue.push(bad, Image(), "second", 8);
  const std::vector<PngWriteQueue::Written> written = queue.takeWritten(true);
  ASSERT_EQ(written.size(), 2u);
  EXPECT_EQ(written[0].line, "first");
  EXPECT_EQ(written[0].tag, 7u);
  EXPECT_FALSE(written[0].error);
  EXPECT_EQ(readPng(good).rgba, makePattern(3, 3).rgba);
  ASSERT_TRUE(written[1].error);
  try {
    std::rethrow_exception(written[1].error);
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), bad + ": cannot write: invalid image: size 0x0 (PNG needs 1x1 to 16384x16384)");
  } catch (...) {
    ADD_FAILURE() << "not a SystemError";
  }
}

TEST(ImageSinkTest, StandardOutputTakesOneImage) {
  EXPECT_EQ(oneImageOnStandardOutput(3),
            "- (standard output) takes one image, and this sequence has 3 frames; give a pattern such as "
            "frame_%04d.png");
}

// ---- compareImages ----

TEST(CompareTest, IdenticalImagesMatchPerfectly) {
  const Image image = makePattern(9, 5);
  const CompareResult r = compareImages(image, image, CompareOptions{});
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.totalPixels, 45u);
  EXPECT_EQ(r.differingFraction, 0.0);
  EXPECT_EQ(r.maxChannelDifference, 0);
  EXPECT_EQ(r.rmse, 0.0);
  EXPECT_TRUE(std::isinf(r.psnr));
  EXPECT_GT(r.psnr, 0);
  EXPECT_TRUE(r.matches);
}

TEST(CompareTest, UniformSmallNoisePassesAtDefaults) {
  const Image reference = makeUniform(16, 8, 100, 150, 200, 250);
  Image actual = reference;
  for (auto& b : actual.rgba) b = static_cast<std::uint8_t>(b + 3);
  const CompareResult r = compareImages(actual, reference, CompareOptions{});
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.maxChannelDifference, 3);
  EXPECT_DOUBLE_EQ(r.rmse, 3.0);
  EXPECT_NEAR(r.psnr, 20.0 * std::log10(85.0), 1e-9);  // 255 / 3 = 85
  EXPECT_TRUE(r.matches);
}

TEST(CompareTest, OneChannelOverToleranceCountsOnePixel) {
  const Image reference = makeUniform(10, 10, 50, 50, 50, 255);
  Image actual = reference;
  actual.pixel(3, 4)[2] = 50 + 9;   // blue only, one level over the default tolerance of 8
  actual.pixel(5, 5)[3] = 255 - 8;  // alpha at exactly the tolerance: not counted
  const CompareResult r = compareImages(actual, reference, CompareOptions{});
  EXPECT_EQ(r.differingPixels, 1u);
  EXPECT_EQ(r.totalPixels, 100u);
  EXPECT_DOUBLE_EQ(r.differingFraction, 0.01);
  EXPECT_EQ(r.maxChannelDifference, 9);
  EXPECT_FALSE(r.matches);  // 1% > 0.1%
  EXPECT_NEAR(r.rmse, std::sqrt((81.0 + 64.0) / 400.0), 1e-12);
}

TEST(CompareTest, DifferingFractionBoundaryIsInclusive) {
  const Image reference = makeUniform(100, 10, 0, 0, 0, 255);  // 1000 pixels
  for (int allowed : {1, 3, 7}) {
    CompareOptions options;
    options.maxDifferingFraction = allowed / 1000.0;
    Image actual = reference;
    for (int i = 0; i < allowed; ++i) actual.pixel(i, 0)[0] = 255;
    EXPECT_TRUE(compareImages(actual, reference, options).matches) << allowed << " pixels";
    actual.pixel(50, 5)[1] = 255;
    const CompareResult over = compareImages(actual, reference, options);
    EXPECT_EQ(over.differingPixels, static_cast<std::size_t>(allowed + 1));
    EXPECT_FALSE(over.matches) << allowed + 1 << " pixels";
  }
  // The default allowance, 0.1%, admits exactly one pixel in 1000.
  Image actual = reference;
  actual.pixel(0, 0)[0] = 255;
  EXPECT_TRUE(compareImages(actual, reference, CompareOptions{}).matches);
  actual.pixel(1, 0)[0] = 255;
  EXPECT_FALSE(compareImages(actual, reference, CompareOptions{}).matches);
}

TEST(CompareTest, SizesDifferThrows) {
  try {
    compareImages(Image(512, 512), Image(256, 256), CompareOptions{});
    ADD_FAILURE() << "no exception";
  } catch (const ImageError& e) {
    EXPECT_STREQ(e.what(), "sizes differ: 512x512 vs 256x256");
  }
  EXPECT_THROW(makeDiffImage(Image(4, 2), Image(2, 4), CompareOptions{}), ImageError);
}

// ---- makeDiffImage ----

TEST(DiffImageTest, HighlightsDifferencesOverGreyReference) {
  const Image reference = makeUniform(4, 1, 200, 200, 200, 255);
  Image actual = reference;
  actual.pixel(1, 0)[0] = 200 + 20;  // over tolerance
  actual.pixel(2, 0)[0] = 255;       // further over tolerance
  actual.pixel(3, 0)[1] = 200 + 2;   // within tolerance
  const Image diff = makeDiffImage(actual, reference, CompareOptions{});
  ASSERT_EQ(diff.width, 4);
  ASSERT_EQ(diff.height, 1);

  const std::uint8_t* same = diff.pixel(0, 0);  // faint grey: equal channels, dim, opaque
  EXPECT_EQ(same[0], same[1]);
  EXPECT_EQ(same[1], same[2]);
  EXPECT_GT(same[0], 48);   // shows the reference, not a flat background
  EXPECT_LT(same[0], 128);  // but dim, so highlights stand out
  EXPECT_EQ(same[3], 255);

  const std::uint8_t* over = diff.pixel(1, 0);  // bright magenta
  EXPECT_GE(over[0], 192);
  EXPECT_EQ(over[1], 0);
  EXPECT_EQ(over[2], over[0]);
  EXPECT_EQ(over[3], 255);
  EXPECT_GT(diff.pixel(2, 0)[0], over[0]);  // a larger difference is brighter

  const std::uint8_t* within = diff.pixel(3, 0);  // dim orange
  EXPECT_GT(within[0], within[1]);
  EXPECT_GT(within[1], within[2]);
  EXPECT_LT(within[0], over[0]);
  EXPECT_EQ(within[3], 255);
}

TEST(DiffImageTest, GreyFollowsReferenceLuminanceAndTransparency) {
  Image reference(3, 1);
  const std::uint8_t white[4] = {255, 255, 255, 255}, black[4] = {0, 0, 0, 255}, clear[4] = {255, 255, 255, 0};
  std::copy(white, white + 4, reference.pixel(0, 0));
  std::copy(black, black + 4, reference.pixel(1, 0));
  std::copy(clear, clear + 4, reference.pixel(2, 0));
  const Image diff = makeDiffImage(reference, reference, CompareOptions{});
  EXPECT_GT(diff.pixel(0, 0)[0], diff.pixel(1, 0)[0] + 50);  // the shape stays recognisable
  EXPECT_EQ(diff.pixel(2, 0)[0], diff.pixel(1, 0)[0]);       // transparent reads as background
}

// ---- formatCompareResult ----

TEST(FormatTest, FormatsTheCliReport) {
  CompareResult r;
  r.differingPixels = 12;
  r.totalPixels = 262144;
  r.differingFraction = 12.0 / 262144.0;
  r.maxChannelDifference = 37;
  r.rmse = 0.4099;
  r.psnr = 55.93;
  r.matches = true;
  EXPECT_EQ(formatCompareResult(r, CompareOptions{}),
            "differing pixels: 12 of 262144 (0.0046%) over tolerance 8 (allowed 0.1%)\n"
            "max channel difference: 37\n"
            "RMSE: 0.41\n"
            "PSNR: 55.9 dB\n"
            "result: match\n");

  const Image reference = makeUniform(4, 2, 10, 10, 10, 255);
  Image actual = reference;
  actual.pixel(0, 0)[0] = 110;
  actual.pixel(1, 0)[0] = 110;
  actual.pixel(2, 0)[0] = 110;
  CompareOptions loose;
  loose.channelTolerance = 2;
  loose.maxDifferingFraction = 0.25;
  const std::string text = formatCompareResult(compareImages(actual, reference, loose), loose);
  EXPECT_NE(text.find("differing pixels: 3 of 8 (37.5%) over tolerance 2 (allowed 25%)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("result: differ\n"), std::string::npos) << text;

  const std::string same = formatCompareResult(compareImages(reference, reference, loose), loose);
  EXPECT_NE(same.find("differing pixels: 0 of 8 (0%)"), std::string::npos) << same;
  EXPECT_NE(same.find("PSNR: inf dB\n"), std::string::npos) << same;
  EXPECT_NE(same.find("result: match\n"), std::string::npos) << same;
}

}  // namespace
}  // namespace quatview
