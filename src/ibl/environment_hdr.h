#pragma once
// Radiance .hdr (RGBE) images as equirectangular environment maps. The header is parsed here and the
// size checked against a budget, and the scanlines are walked once to prove they are complete and
// well-formed, all before stb_image (image/stb_decode.h) decodes: its decoder reads past the end as
// zeros, and loops forever on a run count of 0.
#include <cstdint>
#include <string>

#include "ibl/environment.h"

namespace quatview {

// What the header says, once the header and every scanline are checked (no pixel decoded).
struct RadianceHdrInfo {
  int width = 0, height = 0;
};
RadianceHdrInfo inspectRadianceHdr(const std::string& bytes, const std::string& path, std::uint64_t maxPixels);

// Decodes the bytes of a .hdr file named `path` (for messages). Accepted: "#?RADIANCE" or "#?RGBE",
// FORMAT=32-bit_rle_rgbe, the standard orientation "-Y H +X W", flat or new-style run-length scanlines.
// Throws InputError(path, "", reason) for anything else, a truncated file, or width * height > maxPixels.
// Values are clamped to kMaxRadiance.
EnvironmentMap decodeRadianceHdr(const std::string& bytes, const std::string& path, std::uint64_t maxPixels);

// The largest file decodeRadianceHdr can accept for maxPixels (4 bytes a pixel plus the header).
std::uint64_t maxRadianceHdrBytes(std::uint64_t maxPixels);

// readRegularFile (core/files.h) within maxRadianceHdrBytes, then decodeRadianceHdr.
EnvironmentMap readRadianceHdr(const std::string& path, std::uint64_t maxPixels = kMaxEnvironmentPixels);

}  // namespace quatview
