#pragma once
// PNG texture images decoded by libpng straight into their final RGBA8 buffer: stb_image (tinygltf's
// decoder) holds the inflated rows, the unfiltered image and tinygltf's copy at once, three times the
// image; on a large texture most of the load time is the kernel handing out those pages.
#include <cstddef>
#include <string>
#include <vector>

namespace quatview {

// Decodes a PNG (any bit depth, palette, grey, alpha) to 8-bit RGBA, rows top first, in `out`
// (resized to width*height*4). The caller has checked the size from the header. Returns "" or why not.
std::string decodePngRgba8(const unsigned char* bytes, std::size_t size, int& width, int& height,
                           std::vector<unsigned char>& out);

}  // namespace quatview
