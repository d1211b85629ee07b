// PFM files (Portable Float Map): exact 32-bit floats, for coordinates and depth.
#pragma once

#include <cstdint>
#include <string>

#include "image/float_image.h"

namespace quatview {

// Writes a 1-channel image as "Pf" (greyscale) or a 3-channel one as "PF" (RGB) PFM: header
// "Pf\n<w> <h>\n-1.0\n", then little-endian floats, bottom row first; every bit pattern (NaN, inf, -0.0,
// denormals) is kept. Throws std::invalid_argument for 2 or 4 channels (PFM has no alpha: the caller chooses
// what to drop), ImageError "invalid image: <detail>" (size not 1x1 to 16384x16384, data size wrong) or
// "write failed: <strerror>", and InputError/SystemError like writePng: written through an AtomicFile,
// so a failure leaves the previous target as it was.
void writePfm(const std::string& path, const FloatImage& image);

// Reads a "Pf" (1 channel) or "PF" (3 channels) PFM, either byte order (scale < 0 little-endian, > 0
// big-endian), bit-exact; the scale's magnitude is not applied. Header tokens are separated by any
// whitespace, with exactly one whitespace byte after the scale. Opened like readPng (regular files only).
// The claimed pixel data is checked against the file's size and then against maxBytes (width*height*
// channels*4) before anything is allocated. Throws ImageError "cannot open: <reason>",
// "not a PFM file", "corrupt PFM: unexpected end of file[ (detail)]", "corrupt PFM: bad size: <w> <h>" (not two whole
// numbers >= 1), "corrupt PFM: bad scale: <s>" (not a number, out of double's range, or 0),
// "corrupt PFM: non-finite scale: <s>", "corrupt PFM: extra bytes after the pixel data",
// "read failed: <strerror>", "image too large: WxH (limit 16384x16384)" or "image too large: WxH decodes
// to N bytes, more than the limit of M (--max-image-bytes)".
FloatImage readPfm(const std::string& path, std::uint64_t maxBytes = kDefaultMaxImageBytes);

}  // namespace quatview
