#pragma once
// File helpers shared by the image tests: per-test scratch paths and whole-file bytes.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace quatview::test {

using Bytes = std::vector<std::uint8_t>;

// A per-test path in the build's scratch folder, so parallel test processes never share files.
inline std::string outputPath(const std::string& prefix, const std::string& suffix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/" + prefix + "_" + info->test_suite_name() + "_" + info->name() +
         "_" + suffix;
}

inline Bytes readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

inline void writeFile(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// The errors a PNG reader gives for a `good` PNG with its IHDR CRC broken and with its first IDAT's
// deflate stream broken; `readError` reads a path and returns the ImageError text.
template <typename ReadError>
void expectCorruptPngErrors(const Bytes& good, const std::string& scratchPrefix, ReadError readError) {
  ASSERT_GT(good.size(), 60u);
  Bytes bytes = good;
  bytes[8 + 8 + 3] ^= 0x01;  // IHDR width: the chunk's CRC no longer matches
  writeFile(scratchPrefix + "bad_header.png", bytes);
  EXPECT_EQ(readError(scratchPrefix + "bad_header.png"), "corrupt PNG: IHDR: CRC error");
  bytes = good;
  bytes[8 + 25 + 8 + 2] ^= 0x55;  // inside the first IDAT's deflate stream (past the zlib header)
  writeFile(scratchPrefix + "bad_data.png", bytes);
  const std::string data = readError(scratchPrefix + "bad_data.png");
  EXPECT_EQ(data.rfind("corrupt PNG: IDAT: ", 0), 0u) << data;
}

}  // namespace quatview::test
