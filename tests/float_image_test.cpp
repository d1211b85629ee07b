// Unit tests for quatview_image's float images: FloatImage, PFM and 16-bit PNG I/O, readPngFloat.
#include <gtest/gtest.h>
#include <png.h>

#include <sys/resource.h>

#include <cfloat>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "image/float_image.h"
#include "image/pfm.h"
#include "image/png.h"
#include "test_files.h"

namespace quatview {
namespace {

using test::Bytes;
using test::fileExists;
using test::readFile;
using test::writeFile;

std::string outputPath(const std::string& suffix) { return test::outputPath("float_image_test", suffix); }

Bytes text(const std::string& s) { return Bytes(s.begin(), s.end()); }

Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::uint32_t bitsOf(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

float fromBits(std::uint32_t bits) {
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

Bytes littleEndian(float value) {
  const std::uint32_t b = bitsOf(value);
  return {static_cast<std::uint8_t>(b), static_cast<std::uint8_t>(b >> 8), static_cast<std::uint8_t>(b >> 16),
          static_cast<std::uint8_t>(b >> 24)};
}

Bytes bigEndian(float value) {
  const std::uint32_t b = bitsOf(value);
  return {static_cast<std::uint8_t>(b >> 24), static_cast<std::uint8_t>(b >> 16), static_cast<std::uint8_t>(b >> 8),
          static_cast<std::uint8_t>(b)};
}

// Values PFM must keep bit for bit: NaNs (quiet, signalling, negative, with payloads), infinities, signed
// zeros, denormals, the extremes and ordinary numbers.
const std::vector<std::uint32_t>& specialBits() {
  static const std::vector<std::uint32_t> bits = {
      0x7FC00000u,     0x7FC12345u,     0xFFC00000u,         0x7F800001u,         0xFFBFFFFFu,  // NaNs
      0x7F800000u,     0xFF800000u,                                                             // +-inf
      0x00000000u,     0x80000000u,                                                             // +-0
      0x00000001u,     0x007FFFFFu,     0x80000001u,         0x00400000u,                       // denormals
      bitsOf(FLT_MIN), bitsOf(FLT_MAX), bitsOf(-FLT_MAX),    bitsOf(1e30f),       bitsOf(-3.0e38f),   bitsOf(1.0f),
      bitsOf(0.5f),    bitsOf(-0.1f),   bitsOf(3.14159265f), bitsOf(123456.789f), bitsOf(1.0f / 3.0f)};
  return bits;
}

// An image whose values cycle through specialBits(), offset per channel so channels differ.
FloatImage makeSpecial(int width, int height, int channels) {
  FloatImage image(width, height, channels);
  const auto& bits = specialBits();
  for (std::size_t i = 0; i < image.data.size(); ++i) image.data[i] = fromBits(bits[(i * 7 + i / 3) % bits.size()]);
  return image;
}

// Values in [0, 1] with many distinct 16-bit neighbourhoods, exact k/65535 ones and midpoints included.
FloatImage makeUnitNoise(int width, int height, int channels) {
  FloatImage image(width, height, channels);
  for (std::size_t i = 0; i < image.data.size(); ++i) {
    const auto hash = static_cast<std::uint32_t>((i + 1) * 2654435761u);
    image.data[i] = static_cast<float>(hash >> 8) / static_cast<float>(1u << 24);
  }
  if (image.data.size() > 4) {
    image.data[0] = 0.0f;
    image.data[1] = 1.0f;
    image.data[2] = static_cast<float>((1000.5 / 65535.0));  // as near a rounding midpoint as a float gets
    image.data[3] = 7.0f / 65535.0f;
  }
  return image;
}

// Deterministic pseudo-random levels in [0, 1] (a 32-bit integer hash), so a 16-bit PNG barely compresses.
FloatImage makeNoise(int width, int height, int channels) {
  FloatImage image(width, height, channels);
  for (std::size_t i = 0; i < image.data.size(); ++i) {
    std::uint32_t h = static_cast<std::uint32_t>(i) * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    image.data[i] = static_cast<float>(h & 0xffff) / 65535.0f;
  }
  return image;
}

void expectSameBits(const FloatImage& actual, const FloatImage& expected, const std::string& what) {
  ASSERT_EQ(actual.width, expected.width) << what;
  ASSERT_EQ(actual.height, expected.height) << what;
  ASSERT_EQ(actual.channels, expected.channels) << what;
  ASSERT_EQ(actual.data.size(), expected.data.size()) << what;
  for (std::size_t i = 0; i < expected.data.size(); ++i) {
    ASSERT_EQ(bitsOf(actual.data[i]), bitsOf(expected.data[i])) << what << ": value " << i;
  }
}

template <typename Read>
std::string errorOf(Read read) {
  try {
    read();
  } catch (const ImageError& e) {
    return e.what();
  } catch (const InputError& e) {
    return "InputError: " + e.reason();
  }
  return "(no exception)";
}

std::string pfmError(const std::string& path) {
  return errorOf([&] { readPfm(path); });
}

std::string pngError(const std::string& path) {
  return errorOf([&] { readPngFloat(path); });
}

// Writes a PNG in any colour type / bit depth with libpng directly (rows packed as PNG stores them,
// big-endian for 16-bit), optionally Adam7-interlaced. libpng aborts on error, acceptable in a test helper.
void writeRawPng(const std::string& path, int width, int height, int bitDepth, int colorType, const Bytes& packedRows,
                 const std::function<void(png_structp, png_infop)>& extraChunks = {}, bool interlaced = false) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bitDepth, colorType,
               interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (extraChunks) extraChunks(png, info);
  png_write_info(png, info);
  const std::size_t rowBytes = packedRows.size() / static_cast<std::size_t>(height);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(packedRows.data()) + static_cast<std::size_t>(y) * rowBytes;
  }
  png_write_image(png, rows.data());  // handles the interlace passes
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
}

std::vector<float> over255(std::initializer_list<int> values) {
  std::vector<float> out;
  for (int v : values) out.push_back(static_cast<float>(v) / 255.0f);
  return out;
}

std::vector<float> over65535(std::initializer_list<int> values) {
  std::vector<float> out;
  for (int v : values) out.push_back(static_cast<float>(v) / 65535.0f);
  return out;
}

// The chunk types of a PNG file, in order.
std::vector<std::string> chunkTypes(const Bytes& png) {
  std::vector<std::string> types;
  for (std::size_t at = 8; at + 8 <= png.size();) {
    const std::size_t length = (std::size_t{png[at]} << 24) | (std::size_t{png[at + 1]} << 16) |
                               (std::size_t{png[at + 2]} << 8) | std::size_t{png[at + 3]};
    types.emplace_back(reinterpret_cast<const char*>(&png[at + 4]), 4);
    at += 12 + length;
  }
  return types;
}

// Runs write with the kernel refusing file growth past 1000 bytes (EFBIG instead of SIGXFSZ); returns the
// ImageError message, limits restored.
std::string errorWithSmallFileLimit(const std::function<void()>& write) {
  rlimit saved{};
  EXPECT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 1000;
  void (*savedHandler)(int) = std::signal(SIGXFSZ, SIG_IGN);
  EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string message = errorOf(write);
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, savedHandler);
  return message;
}

// ---- FloatImage ----

TEST(FloatImageTest, ConstructorZeroFillsAndPixelAddressesRowMajor) {
  FloatImage image(5, 3, 3);
  EXPECT_EQ(image.width, 5);
  EXPECT_EQ(image.height, 3);
  EXPECT_EQ(image.channels, 3);
  ASSERT_EQ(image.data.size(), 5u * 3u * 3u);
  for (float v : image.data) EXPECT_EQ(bitsOf(v), 0u);  // +0.0, not -0.0
  EXPECT_EQ(image.pixel(0, 0), image.data.data());
  EXPECT_EQ(image.pixel(4, 2), image.data.data() + std::ptrdiff_t{2 * 5 + 4} * 3);
  const FloatImage& constImage = image;
  EXPECT_EQ(constImage.pixel(1, 1), image.data.data() + std::ptrdiff_t{1 * 5 + 1} * 3);

  FloatImage grey(4, 2, 1);
  EXPECT_EQ(grey.pixel(3, 1), grey.data.data() + 7);
  const FloatImage empty(0, 7, 2);
  EXPECT_TRUE(empty.data.empty());

  const FloatImage defaulted;
  EXPECT_EQ(defaulted.width, 0);
  EXPECT_EQ(defaulted.height, 0);
  EXPECT_EQ(defaulted.channels, 4);
  EXPECT_TRUE(defaulted.data.empty());
}

TEST(FloatImageTest, ConstructorRejectsBadSizesAndChannelCounts) {
  EXPECT_THROW(FloatImage(-1, 2, 1), std::invalid_argument);
  EXPECT_THROW(FloatImage(2, -1, 1), std::invalid_argument);
  EXPECT_THROW(FloatImage(2, 2, 0), std::invalid_argument);
  EXPECT_THROW(FloatImage(2, 2, 5), std::invalid_argument);
  try {
    FloatImage(2, 2, 5);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FloatImage: 5 channels (need 1-4)");
  }
  try {
    FloatImage(-3, 2, 1);
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FloatImage: negative size -3x2");
  }
}

// ---- writePfm / readPfm ----

TEST(PfmTest, WritesTheExactLittleEndianBottomUpLayout) {
  FloatImage grey(2, 2, 1);
  grey.pixel(0, 0)[0] = 1.0f;  // top row
  grey.pixel(1, 0)[0] = 2.0f;
  grey.pixel(0, 1)[0] = -0.5f;  // bottom row: written first
  grey.pixel(1, 1)[0] = std::numeric_limits<float>::infinity();
  writePfm(outputPath("grey.pfm"), grey);
  EXPECT_EQ(readFile(outputPath("grey.pfm")), text("Pf\n2 2\n-1.0\n") + littleEndian(-0.5f) +
                                                  littleEndian(std::numeric_limits<float>::infinity()) +
                                                  littleEndian(1.0f) + littleEndian(2.0f));

  FloatImage rgb(1, 2, 3);
  const float top[3] = {0.25f, 0.5f, 0.75f}, bottom[3] = {-1.0f, 0.0f, 1e-40f};
  std::copy(top, top + 3, rgb.pixel(0, 0));
  std::copy(bottom, bottom + 3, rgb.pixel(0, 1));
  writePfm(outputPath("rgb.pfm"), rgb);
  EXPECT_EQ(readFile(outputPath("rgb.pfm")), text("PF\n1 2\n-1.0\n") + littleEndian(-1.0f) + littleEndian(0.0f) +
                                                 littleEndian(1e-40f) + littleEndian(0.25f) + littleEndian(0.5f) +
                                                 littleEndian(0.75f));
}

TEST(PfmTest, RoundTripKeepsEveryBitForOneAndThreeChannels) {
  const int sizes[][2] = {{7, 3}, {1, 1}, {3, 7}, {13, 1}, {1, 5}, {64, 48}};
  for (int channels : {1, 3}) {
    for (const auto& size : sizes) {
      const FloatImage image = makeSpecial(size[0], size[1], channels);
      const std::string name =
          std::to_string(channels) + "c_" + std::to_string(size[0]) + "x" + std::to_string(size[1]);
      writePfm(outputPath(name + ".pfm"), image);
      expectSameBits(readPfm(outputPath(name + ".pfm")), image, name);
    }
  }
  // Every special value occurs (the image is large enough to cycle through them all).
  const FloatImage big = makeSpecial(64, 48, 1);
  for (std::uint32_t bits : specialBits()) {
    bool found = false;
    for (float v : big.data) found = found || bitsOf(v) == bits;
    EXPECT_TRUE(found) << std::hex << bits;
  }
}

TEST(PfmTest, WriteIsDeterministic) {
  const FloatImage image = makeSpecial(31, 17, 3);
  writePfm(outputPath("a.pfm"), image);
  writePfm(outputPath("b.pfm"), image);
  const Bytes a = readFile(outputPath("a.pfm"));
  EXPECT_EQ(a.size(), std::string("PF\n31 17\n-1.0\n").size() + std::size_t{31} * 17 * 3 * 4);
  EXPECT_EQ(a, readFile(outputPath("b.pfm")));
}

TEST(PfmTest, ReadsBigEndianFilesWrittenByHand) {
  // A positive scale means big-endian; its magnitude (here 4.5) is not applied to the values.
  const float values[6] = {1.0f, -2.5f, 1e-42f, fromBits(0x7FC00ABCu), -0.0f, 65504.0f};
  Bytes file = text("PF\n2 1\n4.5\n");
  for (float v : values) file = file + bigEndian(v);
  writeFile(outputPath("be.pfm"), file);
  const FloatImage image = readPfm(outputPath("be.pfm"));
  ASSERT_EQ(image.width, 2);
  ASSERT_EQ(image.height, 1);
  ASSERT_EQ(image.channels, 3);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(bitsOf(image.data[static_cast<std::size_t>(i)]), bitsOf(values[i])) << i;

  // Greyscale, 1x2: rows come bottom first, so the first float is the bottom pixel.
  writeFile(outputPath("be_grey.pfm"), text("Pf\n1 2\n1\n") + bigEndian(3.0f) + bigEndian(-7.0f));
  const FloatImage grey = readPfm(outputPath("be_grey.pfm"));
  ASSERT_EQ(grey.channels, 1);
  EXPECT_EQ(grey.pixel(0, 0)[0], -7.0f);
  EXPECT_EQ(grey.pixel(0, 1)[0], 3.0f);
}

TEST(PfmTest, AcceptsAnyHeaderWhitespaceAndScaleSpelling) {
  const Bytes data = littleEndian(0.125f) + littleEndian(-8.0f);
  const std::string headers[] = {"Pf 2 1 -1\n", "Pf\t2\r\n1\n-0.25\n", "Pf\n\n  2   1\n-1e0 ", "Pf\r2\n1\r-003.5\r",
                                 "Pf\n2 1\n\v\f-1\t"};
  for (const std::string& header : headers) {
    writeFile(outputPath("ws.pfm"), text(header) + data);
    const FloatImage image = readPfm(outputPath("ws.pfm"));
    ASSERT_EQ(image.width, 2) << header;
    ASSERT_EQ(image.height, 1) << header;
    EXPECT_EQ(image.data, (std::vector<float>{0.125f, -8.0f})) << header;
  }
  writeFile(outputPath("leading_zeros.pfm"), text("Pf\n0002 01\n+1\n") + bigEndian(0.125f) + bigEndian(-8.0f));
  EXPECT_EQ(readPfm(outputPath("leading_zeros.pfm")).data, (std::vector<float>{0.125f, -8.0f}));
}

TEST(PfmTest, MissingFileOrDirectoryThrowsCannotOpen) {
  EXPECT_EQ(pfmError(outputPath("does_not_exist.pfm")), "cannot open: No such file or directory");
  EXPECT_EQ(pfmError(std::string(QUATVIEW_TEST_OUTPUT_DIR)), "cannot open: a directory");
}

TEST(PfmTest, OtherFilesThrowNotAPfm) {
  const std::string files[] = {"",           "hello world\n", "P6\n2 1\n255\nabcdef", "PFM\n2 1\n-1\n", "pf\n1 1\n-1\n",
                               "Pg 1 1 -1\n"};
  for (const std::string& file : files) {
    writeFile(outputPath("other.pfm"), text(file));
    EXPECT_EQ(pfmError(outputPath("other.pfm")), "not a PFM file") << file;
  }
  writePng(outputPath("image.png"), Image(2, 2));
  EXPECT_EQ(pfmError(outputPath("image.png")), "not a PFM file");
}

TEST(PfmTest, TruncatedFilesThrowUnexpectedEnd) {
  writePfm(outputPath("full.pfm"), makeSpecial(5, 4, 3));
  const Bytes full = readFile(outputPath("full.pfm"));
  const std::size_t header = std::string("PF\n5 4\n-1.0\n").size();
  // In the magic, after it, in each number, before the data byte, in the first row, a byte short.
  const std::size_t cuts[] = {
      1, 2, 3, 4, 5, 6, header - 2, header - 1, header, header + 7, full.size() / 2, full.size() - 1};
  for (std::size_t cut : cuts) {
    writeFile(outputPath("cut.pfm"), Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
    // Cut in the header: nothing more to say; cut in the pixels: how many bytes were claimed and found.
    const std::string expected = cut < header ? "corrupt PFM: unexpected end of file"
                                              : "corrupt PFM: unexpected end of file (5x4 with 3 channels needs 240 "
                                                "bytes of pixels, " +
                                                    std::to_string(cut - header) + " follow)";
    EXPECT_EQ(pfmError(outputPath("cut.pfm")), expected) << "cut at " << cut;
  }
}

TEST(PfmTest, BadSizesThrowBadSize) {
  const std::pair<std::string, std::string> cases[] = {
      {"PF\nabc 2\n-1\n", "corrupt PFM: bad size: abc 2"},
      {"PF\n-3 2\n-1\n", "corrupt PFM: bad size: -3 2"},
      {"PF\n3 +2\n-1\n", "corrupt PFM: bad size: 3 +2"},
      {"PF\n0 2\n-1\n", "corrupt PFM: bad size: 0 2"},
      {"Pf\n2 000\n-1\n", "corrupt PFM: bad size: 2 000"},
      {"Pf\n2.5 2\n-1\n", "corrupt PFM: bad size: 2.5 2"},
      {"Pf\n2 1e3\n-1\n", "corrupt PFM: bad size: 2 1e3"},
      {"Pf\n2\x01 3\n-1\n", "corrupt PFM: bad size: 2? 3"},
      {"Pf\n" + std::string(100, '7') + " 3\n-1\n",
       "corrupt PFM: bad size: " + std::string(64, '7') + "... " + std::string(36, '7')},
  };
  for (const auto& [file, message] : cases) {
    writeFile(outputPath("size.pfm"), text(file) + Bytes(64, 0));
    EXPECT_EQ(pfmError(outputPath("size.pfm")), message) << file;
  }
}

TEST(PfmTest, BadOrNonFiniteScalesThrow) {
  const std::pair<std::string, std::string> cases[] = {
      {"abc", "corrupt PFM: bad scale: abc"},        {"0", "corrupt PFM: bad scale: 0"},
      {"-0.0", "corrupt PFM: bad scale: -0.0"},      {"1,5", "corrupt PFM: bad scale: 1,5"},
      {"0x10", "corrupt PFM: bad scale: 0x10"},      {"1e999", "corrupt PFM: bad scale: 1e999"},
      {"++1", "corrupt PFM: bad scale: ++1"},        {"+-1", "corrupt PFM: bad scale: +-1"},
      {"inf", "corrupt PFM: non-finite scale: inf"}, {"-inf", "corrupt PFM: non-finite scale: -inf"},
      {"nan", "corrupt PFM: non-finite scale: nan"}, {"-NaN", "corrupt PFM: non-finite scale: -NaN"},
  };
  for (const auto& [scale, message] : cases) {
    writeFile(outputPath("scale.pfm"), text("Pf\n1 1\n" + scale + "\n") + littleEndian(1.0f));
    EXPECT_EQ(pfmError(outputPath("scale.pfm")), message) << scale;
  }
}

TEST(PfmTest, OversizedDimensionsAreRejectedBeforeReadingData) {
  // No pixel data at all: the size check comes first, so this is not reported as truncated.
  const std::pair<std::string, std::string> cases[] = {
      {"PF\n16385 1\n-1\n", "image too large: 16385x1 (limit 16384x16384)"},
      {"Pf\n1 99999999999999999999\n-1\n", "image too large: 1x99999999999999999999 (limit 16384x16384)"},
      {"Pf\n100000 016385\n-1\n", "image too large: 100000x16385 (limit 16384x16384)"},
  };
  for (const auto& [file, message] : cases) {
    writeFile(outputPath("large.pfm"), text(file));
    EXPECT_EQ(pfmError(outputPath("large.pfm")), message) << file;
  }
  // The limit itself is fine (a 16384x1 greyscale file, 64 KiB of data).
  writeFile(outputPath("limit.pfm"), text("Pf\n16384 1\n-1\n") + Bytes(std::size_t{16384} * 4, 0));
  EXPECT_EQ(readPfm(outputPath("limit.pfm")).width, 16384);
}

TEST(PfmTest, ExtraBytesAfterThePixelsThrow) {
  writePfm(outputPath("good.pfm"), makeSpecial(3, 2, 1));
  const Bytes good = readFile(outputPath("good.pfm"));
  writeFile(outputPath("long.pfm"), good + Bytes{'\n'});
  EXPECT_EQ(pfmError(outputPath("long.pfm")), "corrupt PFM: extra bytes after the pixel data");
  // A CRLF after the scale shifts the data by one byte: caught by the same check.
  Bytes crlf = text("Pf\n3 2\n-1.0\r\n");
  crlf.insert(crlf.end(), good.begin() + static_cast<std::ptrdiff_t>(std::string("Pf\n3 2\n-1.0\n").size()),
              good.end());
  writeFile(outputPath("crlf.pfm"), crlf);
  EXPECT_EQ(pfmError(outputPath("crlf.pfm")), "corrupt PFM: extra bytes after the pixel data");
}

TEST(PfmTest, WriteRejectsOtherChannelCountsAndInvalidImages) {
  for (int channels : {2, 4}) {
    try {
      writePfm(outputPath("channels.pfm"), FloatImage(2, 2, channels));
      ADD_FAILURE() << "no exception for " << channels;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), "writePfm: PFM holds 1 or 3 channels, not " + std::to_string(channels));
    }
  }
  EXPECT_EQ(errorOf([&] { writePfm(outputPath("empty.pfm"), FloatImage(0, 0, 1)); }),
            "invalid image: size 0x0 (PFM needs 1x1 to 16384x16384)");
  EXPECT_EQ(errorOf([&] { writePfm(outputPath("wide.pfm"), FloatImage(16385, 1, 1)); }),
            "invalid image: size 16385x1 (PFM needs 1x1 to 16384x16384)");
  FloatImage inconsistent(2, 2, 3);
  inconsistent.data.pop_back();
  EXPECT_EQ(errorOf([&] { writePfm(outputPath("inconsistent.pfm"), inconsistent); }),
            "invalid image: 11 floats for 2x2 with 3 channels");
  FloatImage noChannels(2, 2, 1);
  noChannels.channels = 0;
  EXPECT_EQ(errorOf([&] { writePfm(outputPath("inconsistent.pfm"), noChannels); }),
            "invalid image: 0 channels (need 1-4)");
  EXPECT_EQ(
      errorOf([&] { writePfm(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/no_such_dir/out.pfm", FloatImage(1, 1, 1)); }),
      "InputError: cannot write: No such file or directory (its folder does not exist)");
  EXPECT_FALSE(fileExists(outputPath("channels.pfm")));
  EXPECT_FALSE(fileExists(outputPath("empty.pfm")));
  EXPECT_FALSE(fileExists(outputPath("inconsistent.pfm")));
}

TEST(PfmTest, ClaimedSizeIsCheckedAgainstTheFileBeforeAllocating) {
  // 84 bytes claiming 16384x16384 floats (1 GiB): refused from the file's size, nothing allocated.
  std::string bytes = "Pf\n16384 16384\n-1.0\n";
  bytes.resize(84, '\0');
  writeFile(outputPath("claims.pfm"), Bytes(bytes.begin(), bytes.end()));
  EXPECT_EQ(pfmError(outputPath("claims.pfm")),
            "corrupt PFM: unexpected end of file (16384x16384 with 1 channel needs 1073741824 bytes of pixels, 64 "
            "follow)");
}

TEST(PfmTest, ReadBudgetIsCheckedBeforeAllocating) {
  writePfm(outputPath("budget.pfm"), makeSpecial(8, 4, 3));
  EXPECT_EQ(readPfm(outputPath("budget.pfm"), std::uint64_t{8} * 4 * 3 * 4).width, 8);  // exactly the budget
  EXPECT_EQ(errorOf([&] { readPfm(outputPath("budget.pfm"), std::uint64_t{8} * 4 * 3 * 4 - 1); }),
            "image too large: 8x4 decodes to 384 bytes, more than the limit of 383 (--max-image-bytes)");
}

TEST(PngFloatTest, ReadBudgetIsCheckedBeforeAllocating) {
  writePng16(outputPath("budget.png"), FloatImage(8, 4, 2));
  EXPECT_EQ(readPngFloat(outputPath("budget.png"), std::uint64_t{8} * 4 * 2 * 4).width, 8);  // two channels of floats
  EXPECT_EQ(errorOf([&] { readPngFloat(outputPath("budget.png"), std::uint64_t{8} * 4 * 2 * 4 - 1); }),
            "image too large: 8x4 decodes to 256 bytes, more than the limit of 255 (--max-image-bytes)");
}

TEST(PfmTest, WriteErrorMidFileThrowsAndRemovesThePartialFile) {
  const FloatImage image = makeSpecial(64, 64, 3);  // 48 KiB
  EXPECT_EQ(errorWithSmallFileLimit([&] { writePfm(outputPath("big.pfm"), image); }), "write failed: File too large");
  EXPECT_FALSE(fileExists(outputPath("big.pfm")));
}

// ---- writePng16 / readPngFloat ----

TEST(Png16Test, EveryExactLevelRoundTripsExactly) {
  FloatImage image(256, 256, 1);  // all 65536 levels k / 65535
  for (std::size_t k = 0; k < image.data.size(); ++k) image.data[k] = static_cast<float>(k) / 65535.0f;
  writePng16(outputPath("levels.png"), image);
  const FloatImage back = readPngFloat(outputPath("levels.png"));
  expectSameBits(back, image, "levels");
}

TEST(Png16Test, RoundTripIsWithinHalfALevelForOneToFourChannels) {
  for (int channels : {1, 2, 3, 4}) {
    const FloatImage image = makeUnitNoise(37, 23, channels);
    const std::string path = outputPath(std::to_string(channels) + ".png");
    writePng16(path, image);
    const FloatImage back = readPngFloat(path);
    ASSERT_EQ(back.width, 37);
    ASSERT_EQ(back.height, 23);
    ASSERT_EQ(back.channels, channels);
    for (std::size_t i = 0; i < image.data.size(); ++i) {
      const double v = image.data[i];
      const long level = std::lround(v * 65535.0);
      // Exactly the nearest level, read back as the nearest float to level / 65535 ...
      ASSERT_EQ(back.data[i], static_cast<float>(level) / 65535.0f) << channels << " channels, value " << i;
      // ... so within half a level, plus the float rounding of level / 65535 (half an ulp below 1).
      ASSERT_LE(std::fabs(static_cast<double>(back.data[i]) - v), 0.5 / 65535.0 + 0x1p-25) << v;
    }
  }
}

TEST(Png16Test, ValuesOutsideTheUnitRangeClamp) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  FloatImage image(9, 1, 1);
  image.data = {-1.0f, -0.0f, -1e-30f, 1.0000001f, 1.5f, 1e30f, inf, -inf, nan};
  writePng16(outputPath("clamp.png"), image);
  const FloatImage back = readPngFloat(outputPath("clamp.png"));
  EXPECT_EQ(back.data, (std::vector<float>{0, 0, 0, 1, 1, 1, 1, 0, 0}));
  EXPECT_EQ(bitsOf(back.data[1]), 0u);  // -0.0 reads back as +0.0
}

TEST(Png16Test, WriteIsDeterministicWithOnlyCriticalChunks) {
  const int colorTypes[] = {0, 4, 2, 6};  // grey, grey+alpha, RGB, RGBA
  for (int channels = 1; channels <= 4; ++channels) {
    const FloatImage image = makeUnitNoise(31, 17, channels);
    writePng16(outputPath("a.png"), image);
    writePng16(outputPath("b.png"), image);
    const Bytes a = readFile(outputPath("a.png"));
    ASSERT_GT(a.size(), 8u + 25u);
    EXPECT_EQ(a, readFile(outputPath("b.png"))) << channels;
    const std::vector<std::string> types = chunkTypes(a);
    ASSERT_GE(types.size(), 3u);
    EXPECT_EQ(types.front(), "IHDR");
    EXPECT_EQ(types.back(), "IEND");
    for (std::size_t i = 1; i + 1 < types.size(); ++i) EXPECT_EQ(types[i], "IDAT");
    EXPECT_EQ(a[8 + 8 + 8], 16);                                    // IHDR bit depth
    EXPECT_EQ(a[8 + 8 + 9], colorTypes[channels - 1]) << channels;  // IHDR colour type
    EXPECT_EQ(a[8 + 8 + 12], 0);                                    // not interlaced
  }
}

TEST(Png16Test, SamplesAreStoredBigEndianAsLevels) {
  // Decode with libpng's simplified API (no transforms) to check the stored samples independently.
  FloatImage image(3, 1, 1);
  image.data = {0.0f, 0.5f, 1.0f};  // levels 0, 32768 (32767.5 rounds up), 65535
  writePng16(outputPath("levels.png"), image);
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  ASSERT_NE(png_image_begin_read_from_file(&png, outputPath("levels.png").c_str()), 0);
  png.format = PNG_FORMAT_LINEAR_Y;  // 16-bit grey, as stored (the file has no gAMA, so no conversion)
  std::uint16_t samples[3] = {};
  ASSERT_NE(png_image_finish_read(&png, nullptr, samples, 0, nullptr), 0);
  EXPECT_EQ(samples[0], 0);
  EXPECT_EQ(samples[1], 32768);
  EXPECT_EQ(samples[2], 65535);
}

TEST(PngFloatTest, ReadsEightBitPngsFromWritePngExactly) {
  Image image(16, 16);  // every byte value in every channel
  for (std::size_t i = 0; i < image.rgba.size(); ++i)
    image.rgba[i] = static_cast<std::uint8_t>((i * 37 + i / 11) & 0xff);
  for (int k = 0; k < 256; ++k) image.rgba[static_cast<std::size_t>(k) * 4 + 1] = static_cast<std::uint8_t>(k);
  writePng(outputPath("rgba8.png"), image);
  const FloatImage back = readPngFloat(outputPath("rgba8.png"));
  ASSERT_EQ(back.width, 16);
  ASSERT_EQ(back.height, 16);
  ASSERT_EQ(back.channels, 4);
  ASSERT_EQ(back.data.size(), image.rgba.size());
  for (std::size_t i = 0; i < image.rgba.size(); ++i) {
    ASSERT_EQ(back.data[i], static_cast<float>(image.rgba[i]) / 255.0f) << i;
  }
}

TEST(PngFloatTest, ReadsGreyGreyAlphaAndRgbWithTheirOwnChannelCounts) {
  writeRawPng(outputPath("grey8.png"), 3, 1, 8, PNG_COLOR_TYPE_GRAY, {0, 128, 255});
  FloatImage image = readPngFloat(outputPath("grey8.png"));
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.data, over255({0, 128, 255}));

  writeRawPng(outputPath("grey4.png"), 4, 1, 4, PNG_COLOR_TYPE_GRAY, {0x8F, 0x30});  // k / 15
  image = readPngFloat(outputPath("grey4.png"));
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.data, (std::vector<float>{8.0f / 15.0f, 1.0f, 3.0f / 15.0f, 0.0f}));

  writeRawPng(outputPath("grey1.png"), 3, 1, 1, PNG_COLOR_TYPE_GRAY, {0xA0});  // bits 1 0 1
  EXPECT_EQ(readPngFloat(outputPath("grey1.png")).data, (std::vector<float>{1, 0, 1}));

  writeRawPng(outputPath("greyalpha.png"), 2, 1, 8, PNG_COLOR_TYPE_GRAY_ALPHA, {200, 1, 100, 128});
  image = readPngFloat(outputPath("greyalpha.png"));
  EXPECT_EQ(image.channels, 2);
  EXPECT_EQ(image.data, over255({200, 1, 100, 128}));

  writeRawPng(outputPath("rgb.png"), 2, 2, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 40, 50, 60, 200, 150, 100, 255, 0, 7});
  image = readPngFloat(outputPath("rgb.png"));
  EXPECT_EQ(image.channels, 3);
  ASSERT_EQ(image.height, 2);
  EXPECT_EQ(image.data, over255({1, 2, 3, 40, 50, 60, 200, 150, 100, 255, 0, 7}));

  // A tRNS colour key becomes an alpha channel: 0 for exactly that colour.
  writeRawPng(outputPath("rgbkey.png"), 2, 1, 8, PNG_COLOR_TYPE_RGB, {1, 2, 3, 4, 5, 6},
              [](png_structp p, png_infop i) {
                png_color_16 key{};
                key.red = 1;
                key.green = 2;
                key.blue = 3;
                png_set_tRNS(p, i, nullptr, 0, &key);
              });
  image = readPngFloat(outputPath("rgbkey.png"));
  EXPECT_EQ(image.channels, 4);
  EXPECT_EQ(image.data, over255({1, 2, 3, 0, 4, 5, 6, 255}));
}

TEST(PngFloatTest, ReadsSixteenBitPngsAsLevelsWithoutGammaChange) {
  // A gAMA chunk for linear light: an sRGB-converting reader would change every mid value.
  const auto linearGamma = [](png_structp p, png_infop i) { png_set_gAMA_fixed(p, i, PNG_GAMMA_LINEAR); };
  writeRawPng(outputPath("rgba16.png"), 2, 1, 16, PNG_COLOR_TYPE_RGB_ALPHA,
              {0xC8, 0xC8, 0x80, 0x00, 0x10, 0x10, 0x00, 0x01, 0x80, 0x80, 0x40, 0x41, 0x20, 0x20, 0xFF, 0xFF},
              linearGamma);
  FloatImage image = readPngFloat(outputPath("rgba16.png"));
  EXPECT_EQ(image.channels, 4);
  EXPECT_EQ(image.data, over65535({0xC8C8, 0x8000, 0x1010, 0x0001, 0x8080, 0x4041, 0x2020, 0xFFFF}));

  writeRawPng(outputPath("grey16.png"), 3, 1, 16, PNG_COLOR_TYPE_GRAY, {0x80, 0x01, 0x00, 0x00, 0xFF, 0xFF},
              [](png_structp p, png_infop i) { png_set_gAMA(p, i, 1.0 / 2.2); });
  image = readPngFloat(outputPath("grey16.png"));
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.data, over65535({0x8001, 0, 0xFFFF}));

  writeRawPng(outputPath("greyalpha16.png"), 1, 1, 16, PNG_COLOR_TYPE_GRAY_ALPHA, {0x12, 0x34, 0xAB, 0xCD},
              [](png_structp p, png_infop i) { png_set_sRGB(p, i, PNG_sRGB_INTENT_PERCEPTUAL); });
  image = readPngFloat(outputPath("greyalpha16.png"));
  EXPECT_EQ(image.channels, 2);
  EXPECT_EQ(image.data, over65535({0x1234, 0xABCD}));

  writeRawPng(outputPath("rgb16.png"), 1, 1, 16, PNG_COLOR_TYPE_RGB, {0x40, 0x40, 0x00, 0x00, 0xFF, 0xFE});
  image = readPngFloat(outputPath("rgb16.png"));
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.data, over65535({0x4040, 0, 0xFFFE}));

  // An 8-bit file with a linear gAMA is not converted either.
  writeRawPng(outputPath("grey8_linear.png"), 2, 1, 8, PNG_COLOR_TYPE_GRAY, {64, 192}, linearGamma);
  EXPECT_EQ(readPngFloat(outputPath("grey8_linear.png")).data, over255({64, 192}));
}

TEST(PngFloatTest, ExpandsPalettesToRgbOrRgba) {
  writeRawPng(outputPath("palette8.png"), 3, 1, 8, PNG_COLOR_TYPE_PALETTE, {2, 0, 1}, [](png_structp p, png_infop i) {
    png_color palette[3] = {{10, 20, 30}, {200, 150, 100}, {255, 0, 128}};
    png_set_PLTE(p, i, palette, 3);
  });
  FloatImage image = readPngFloat(outputPath("palette8.png"));
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.data, over255({255, 0, 128, 10, 20, 30, 200, 150, 100}));

  writeRawPng(outputPath("palette_trns.png"), 3, 1, 8, PNG_COLOR_TYPE_PALETTE, {2, 0, 1},
              [](png_structp p, png_infop i) {
                png_color palette[3] = {{10, 20, 30}, {200, 150, 100}, {255, 0, 128}};
                png_set_PLTE(p, i, palette, 3);
                png_byte alpha[2] = {255, 77};  // entries past the tRNS list are opaque
                png_set_tRNS(p, i, alpha, 2, nullptr);
              });
  image = readPngFloat(outputPath("palette_trns.png"));
  EXPECT_EQ(image.channels, 4);
  EXPECT_EQ(image.data, over255({255, 0, 128, 255, 10, 20, 30, 255, 200, 150, 100, 77}));

  writeRawPng(outputPath("palette2.png"), 4, 1, 2, PNG_COLOR_TYPE_PALETTE, {0x1B}, [](png_structp p, png_infop i) {
    png_color palette[4] = {{10, 20, 30}, {200, 150, 100}, {255, 0, 128}, {1, 2, 3}};
    png_set_PLTE(p, i, palette, 4);
  });
  image = readPngFloat(outputPath("palette2.png"));  // indices 0 1 2 3
  EXPECT_EQ(image.channels, 3);
  EXPECT_EQ(image.data, over255({10, 20, 30, 200, 150, 100, 255, 0, 128, 1, 2, 3}));
}

TEST(PngFloatTest, InterlacedFilesReadLikeNonInterlacedOnes) {
  for (int bitDepth : {8, 16}) {
    const int width = 13, height = 11, channels = 3;
    Bytes rows(static_cast<std::size_t>(width * height * channels * bitDepth / 8));
    for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = static_cast<std::uint8_t>((i * 2654435761u) >> 13);
    const std::string depth = std::to_string(bitDepth);
    writeRawPng(outputPath("plain" + depth + ".png"), width, height, bitDepth, PNG_COLOR_TYPE_RGB, rows);
    writeRawPng(outputPath("adam7_" + depth + ".png"), width, height, bitDepth, PNG_COLOR_TYPE_RGB, rows, {}, true);
    ASSERT_EQ(readFile(outputPath("adam7_" + depth + ".png"))[8 + 8 + 12], 1);  // really interlaced
    const FloatImage plain = readPngFloat(outputPath("plain" + depth + ".png"));
    const FloatImage adam7 = readPngFloat(outputPath("adam7_" + depth + ".png"));
    expectSameBits(adam7, plain, "Adam7 " + depth);
    const float first =
        bitDepth == 8 ? static_cast<float>(rows[0]) / 255.0f : static_cast<float>((rows[0] << 8) | rows[1]) / 65535.0f;
    EXPECT_EQ(plain.data[0], first);
  }
}

TEST(PngFloatTest, MissingFileThrowsCannotOpen) {
  EXPECT_EQ(pngError(outputPath("does_not_exist.png")), "cannot open: No such file or directory");
  EXPECT_EQ(pngError(std::string(QUATVIEW_TEST_OUTPUT_DIR)), "cannot open: a directory");
}

TEST(PngFloatTest, NonPngFileThrowsNotAPng) {
  writeFile(outputPath("text.png"), text("hello world\n"));
  EXPECT_EQ(pngError(outputPath("text.png")), "not a PNG file");
  writeFile(outputPath("empty.png"), Bytes{});
  EXPECT_EQ(pngError(outputPath("empty.png")), "not a PNG file");
  writePfm(outputPath("image.pfm"), FloatImage(2, 2, 1));
  EXPECT_EQ(pngError(outputPath("image.pfm")), "not a PNG file");
}

TEST(PngFloatTest, TruncatedPngThrowsCorrupt) {
  const FloatImage noisy = makeNoise(64, 64, 4);
  writePng16(outputPath("full.png"), noisy);
  const Bytes full = readFile(outputPath("full.png"));
  ASSERT_GT(full.size(), 30000u);

  // In IDAT, in IHDR, in the signature, and the IEND chunk missing (readPng accepts that one; this is stricter).
  const std::size_t cuts[] = {full.size() / 2, 30, 4, full.size() - 12, full.size() - 1};
  for (std::size_t cut : cuts) {
    writeFile(outputPath("cut.png"), Bytes(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(cut)));
    EXPECT_EQ(pngError(outputPath("cut.png")), "corrupt PNG: unexpected end of file") << "cut at " << cut;
  }
}

TEST(PngFloatTest, CorruptDataThrowsCorruptWithLibpngMessage) {
  writePng16(outputPath("good.png"), makeUnitNoise(16, 16, 3));
  test::expectCorruptPngErrors(readFile(outputPath("good.png")), outputPath(""),
                               [](const std::string& path) { return pngError(path); });
}

TEST(PngFloatTest, OversizedDimensionsAreRejectedBeforeDecoding) {
  writeRawPng(outputPath("wide.png"), kMaxImageDimension + 1, 1, 1, PNG_COLOR_TYPE_GRAY, Bytes(2049, 0));
  EXPECT_EQ(pngError(outputPath("wide.png")), "image too large: 16385x1 (limit 16384x16384)");
  writeRawPng(outputPath("tall.png"), 1, kMaxImageDimension + 1, 1, PNG_COLOR_TYPE_GRAY,
              Bytes(static_cast<std::size_t>(kMaxImageDimension) + 1, 0));
  EXPECT_EQ(pngError(outputPath("tall.png")), "image too large: 1x16385 (limit 16384x16384)");
}

TEST(Png16Test, WriteRejectsBadTargetsAndInvalidImages) {
  EXPECT_EQ(
      errorOf([&] { writePng16(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/no_such_dir/out.png", FloatImage(2, 2, 4)); }),
      "InputError: cannot write: No such file or directory (its folder does not exist)");
  EXPECT_EQ(errorOf([&] { writePng16(outputPath("empty.png"), FloatImage()); }),
            "invalid image: size 0x0 (PNG needs 1x1 to 16384x16384)");
  EXPECT_EQ(errorOf([&] { writePng16(outputPath("tall.png"), FloatImage(1, 16385, 1)); }),
            "invalid image: size 1x16385 (PNG needs 1x1 to 16384x16384)");
  FloatImage inconsistent(2, 2, 4);
  inconsistent.data.pop_back();
  EXPECT_EQ(errorOf([&] { writePng16(outputPath("inconsistent.png"), inconsistent); }),
            "invalid image: 15 floats for 2x2 with 4 channels");
  FloatImage fiveChannels(2, 2, 4);
  fiveChannels.channels = 5;
  EXPECT_EQ(errorOf([&] { writePng16(outputPath("inconsistent.png"), fiveChannels); }),
            "invalid image: 5 channels (need 1-4)");
  EXPECT_FALSE(fileExists(outputPath("empty.png")));
  EXPECT_FALSE(fileExists(outputPath("tall.png")));
  EXPECT_FALSE(fileExists(outputPath("inconsistent.png")));
}

TEST(Png16Test, WriteErrorMidFileThrowsAndRemovesThePartialFile) {
  const FloatImage noisy = makeNoise(64, 64, 4);  // ~32 KiB as PNG
  EXPECT_EQ(errorWithSmallFileLimit([&] { writePng16(outputPath("big.png"), noisy); }), "write failed: File too large");
  EXPECT_FALSE(fileExists(outputPath("big.png")));
}

}  // namespace
}  // namespace quatview
