#include "ibl/environment_hdr.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "core/files.h"
#include "image/stb_decode.h"

namespace quatview {

namespace {

constexpr std::size_t kMaxHeaderBytes = 65536;
constexpr std::size_t kMaxLineBytes = 1000;  // under stb_image's 1024-byte token buffer

struct Header {
  int width = 0, height = 0;
  std::size_t payload = 0;  // offset of the first scanline
};

// The next '\n'-terminated line at `pos` (without the newline); false at the end of the header budget.
bool nextLine(const std::string& bytes, std::size_t& pos, std::string& line) {
  const std::size_t end = bytes.find('\n', pos);
  if (end == std::string::npos || end > kMaxHeaderBytes || end - pos > kMaxLineBytes) return false;
  line = bytes.substr(pos, end - pos);
  pos = end + 1;
  return true;
}

// A decimal number of 1-9 digits at text[pos], no sign (so it cannot overflow an int).
bool parseCount(const std::string& text, std::size_t& pos, int& value) {
  const std::size_t start = pos;
  while (pos < text.size() && pos - start < 10 && text[pos] >= '0' && text[pos] <= '9') ++pos;
  if (pos == start || pos - start > 9) return false;
  value = std::stoi(text.substr(start, pos - start));
  return true;
}

Header parseHeader(const std::string& bytes, const std::string& path, std::uint64_t maxPixels) {
  const auto fail = [&path](const std::string& reason) { return InputError(path, "", reason); };
  std::size_t pos = 0;
  std::string line;
  if (!nextLine(bytes, pos, line) || (line != "#?RADIANCE" && line != "#?RGBE")) {
    throw fail("not a Radiance .hdr file (no #?RADIANCE line)");
  }
  bool rgbe = false;
  for (;;) {
    if (!nextLine(bytes, pos, line)) throw fail("truncated header (no blank line before the size)");
    if (line.empty()) break;
    if (line.rfind("FORMAT=", 0) == 0) {
      if (line != "FORMAT=32-bit_rle_rgbe") throw fail("unsupported " + line + " (only 32-bit_rle_rgbe)");
      rgbe = true;
    }
  }
  if (!rgbe) throw fail("no FORMAT=32-bit_rle_rgbe line in the header");
  if (!nextLine(bytes, pos, line)) throw fail("truncated header (no size line)");
  Header header;
  std::size_t at = 3;
  bool ok = line.rfind("-Y ", 0) == 0 && parseCount(line, at, header.height);
  while (ok && at < line.size() && line[at] == ' ') ++at;
  ok = ok && line.compare(at, 3, "+X ") == 0;
  at += 3;
  ok = ok && parseCount(line, at, header.width) && at == line.size();
  if (!ok) throw fail("unsupported size line \"" + line.substr(0, 40) + "\" (only \"-Y H +X W\")");
  if (header.width < 1 || header.height < 1) throw fail("empty image");
  const std::uint64_t pixels = static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height);
  if (pixels > maxPixels) {
    throw fail(std::to_string(header.width) + " x " + std::to_string(header.height) +
               " pixels is more than the limit of " + std::to_string(maxPixels));
  }
  header.payload = pos;
  return header;
}

// Walks the scanlines as stb_image's decoder will, reading nothing it would not: proves every byte it
// needs is there and every run is well-formed (a run count of 0 would make stb_image loop forever).
void checkScanlines(const std::string& bytes, const Header& header, const std::string& path) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::size_t size = bytes.size();
  const std::size_t w = static_cast<std::size_t>(header.width), flatBytes = w * header.height * 4;
  std::size_t pos = header.payload;
  const auto truncated = [&] { return InputError(path, "", "truncated pixel data"); };
  if (header.width < 8 || header.width >= 32768) {  // stb_image reads these as flat pixels only
    if (size - pos < flatBytes) throw truncated();
    return;
  }
  for (int row = 0; row < header.height; ++row) {
    if (size - pos < 4) throw truncated();
    const unsigned char* p = data + pos;
    if (p[0] != 2 || p[1] != 2 || (p[2] & 0x80) != 0) {
      // Not run-length encoded: stb_image then reads the whole image as flat pixels from here.
      if (size - pos < flatBytes) throw truncated();
      return;
    }
    if ((static_cast<std::size_t>(p[2]) << 8 | p[3]) != w) {
      throw InputError(path, "scanline " + std::to_string(row), "run-length scanline of the wrong width");
    }
    pos += 4;
    for (int channel = 0; channel < 4; ++channel) {
      for (std::size_t x = 0; x < w;) {
        if (pos >= size) throw truncated();
        const unsigned count = data[pos++];
        const bool run = count > 128;
        const std::size_t n = run ? count - 128 : count, payload = run ? 1 : n;
        if (n == 0 || n > w - x) {
          throw InputError(path, "scanline " + std::to_string(row), "bad run length " + std::to_string(n));
        }
        if (size - pos < payload) throw truncated();
        pos += payload;
        x += n;
      }
    }
  }
}

}  // namespace

std::uint64_t maxRadianceHdrBytes(std::uint64_t maxPixels) { return 4 * maxPixels + kMaxHeaderBytes; }

RadianceHdrInfo inspectRadianceHdr(const std::string& bytes, const std::string& path, std::uint64_t maxPixels) {
  const Header header = parseHeader(bytes, path, maxPixels);
  checkScanlines(bytes, header, path);
  return {header.width, header.height};
}

EnvironmentMap decodeRadianceHdr(const std::string& bytes, const std::string& path, std::uint64_t maxPixels) {
  const RadianceHdrInfo header = inspectRadianceHdr(bytes, path, maxPixels);
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError(path, "", "file too large");
  }
  EnvironmentMap map;
  if (const std::string why = decodeStbRadiance(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                                                map.width, map.height, map.rgb);
      !why.empty())
    throw InputError(path, "", "cannot decode: " + why);
  if (map.width != header.width || map.height != header.height)
    throw InputError(path, "", "decoded size differs from header");
  for (float& v : map.rgb) v = std::isfinite(v) ? std::clamp(v, 0.0f, kMaxRadiance) : 0.0f;
  return map;
}

EnvironmentMap readRadianceHdr(const std::string& path, std::uint64_t maxPixels) {
  return decodeRadianceHdr(readRegularFile(path, maxRadianceHdrBytes(maxPixels)), path, maxPixels);
}

}  // namespace quatview
