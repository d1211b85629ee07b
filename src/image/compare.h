// Pixel comparison of a rendered image against a reference image.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "image/image.h"

namespace quatview {

// Default thresholds, in one place. llvmpipe renders the same input to the same bytes, so these only
// need room for another rasteriser build's rounding (1-3 levels, on edge pixels) while catching a small
// rotation error. Measured on the default model at 512x512 (docs/TESTING.md): a 0.25 degree turn puts
// 0.34% of the pixels over 8 levels (max difference 138), 0.1 degree 0.12%; so 0.1% catches 0.25 degree
// with a 3x margin, and noise below 9 levels never counts.
inline constexpr int kDefaultChannelTolerance = 8;             // levels, 0-255
inline constexpr double kDefaultMaxDifferingFraction = 0.001;  // 0-1 (0.1% of the pixels)

// How strict a comparison is.
struct CompareOptions {
  // A pixel differs when any of R, G, B, A differs by more than this many levels (0-255; 255 = never).
  int channelTolerance = kDefaultChannelTolerance;
  // The images match when differingPixels / totalPixels <= this (0-1).
  double maxDifferingFraction = kDefaultMaxDifferingFraction;
};

// Statistics of one comparison.
struct CompareResult {
  std::size_t differingPixels = 0;  // pixels with some channel difference > channelTolerance
  std::size_t totalPixels = 0;      // width*height
  double differingFraction = 0;     // differingPixels / totalPixels, 0-1 (0 for empty images)
  int maxChannelDifference = 0;     // largest |actual - reference| over all pixels and channels, 0-255
  double rmse = 0;                  // root mean square difference over all channels, in levels (0-255)
  double psnr = 0;                  // dB, 20*log10(255/rmse); +infinity when identical
  bool matches = false;             // differingFraction <= maxDifferingFraction
};

// One pixel's difference, RGBA at `a` and `b`: adds the squares of its channel differences to `sumSquares`
// and returns the largest channel difference (0-255).
inline int pixelDifference(const std::uint8_t* a, const std::uint8_t* b, std::uint64_t& sumSquares) {
  int pixelMax = 0;
  for (int c = 0; c < 4; ++c) {
    const int d = std::abs(int{a[c]} - int{b[c]});
    sumSquares += static_cast<std::uint64_t>(d * d);
    pixelMax = std::max(pixelMax, d);
  }
  return pixelMax;
}

// Throws ImageError "sizes differ: WxH vs WxH" (actual first) when the sizes differ, "invalid image: ..."
// when a pixel buffer does not match its size.
void requireComparable(const Image& actual, const Image& reference);

// Compares two images channel by channel (alpha included, straight not premultiplied).
// Throws ImageError "sizes differ: WxH vs WxH" (actual first) when the sizes differ.
CompareResult compareImages(const Image& actual, const Image& reference, const CompareOptions& options = {});

// Same-size opaque diff image: the reference as faint grey (its luminance composited over black, at 25%
// contrast on a dark base), pixels over tolerance in bright magenta (brighter for larger differences),
// pixels that differ only within tolerance in dim orange. Throws ImageError like compareImages.
Image makeDiffImage(const Image& actual, const Image& reference, const CompareOptions& options = {});

// Multi-line "key: value" report, each line ending in '\n', e.g.
//   differing pixels: 12 of 262144 (0.0046%) over tolerance 8 (allowed 0.1%)
//   max channel difference: 37
//   RMSE: 0.41
//   PSNR: 55.9 dB          ("PSNR: inf dB" when identical)
//   result: match          (or "result: differ")
std::string formatCompareResult(const CompareResult& r, const CompareOptions& o);

}  // namespace quatview
