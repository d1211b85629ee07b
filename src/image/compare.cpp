#include "image/compare.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace quatview {

namespace {

// Diff image palette. The grey base is kept dark so the highlights stand out.
constexpr int kGreyBase = 48;             // grey level of a black reference pixel
constexpr double kGreyContrast = 0.25;    // grey = base + contrast * luminance: 48..112
constexpr std::uint8_t kWithinRed = 160;  // dim orange: differs, but within tolerance
constexpr std::uint8_t kWithinGreen = 96;
constexpr int kOverMinLevel = 192;  // magenta brightness just over tolerance...
constexpr int kOverMaxLevel = 255;  // ...and at the largest possible difference

// Absorbs rounding in differingFraction so "exactly at the allowed fraction" matches; far below the
// fraction one pixel makes even at the 16384x16384 size limit (~3.7e-9).
constexpr double kFractionEpsilon = 1e-12;

}  // namespace

void requireComparable(const Image& actual, const Image& reference) {
  if (actual.width != reference.width || actual.height != reference.height) {
    throw ImageError("sizes differ: " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " vs " +
                     std::to_string(reference.width) + "x" + std::to_string(reference.height));
  }
  const std::size_t bytes =
      static_cast<std::size_t>(std::max(actual.width, 0)) * static_cast<std::size_t>(std::max(actual.height, 0)) * 4;
  if (actual.rgba.size() != bytes || reference.rgba.size() != bytes) {
    throw ImageError("invalid image: pixel buffer does not match " + std::to_string(actual.width) + "x" +
                     std::to_string(actual.height) + " RGBA");
  }
}

namespace {

// Largest absolute channel difference of one pixel, 0-255.
int pixelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int{a[c]} - int{b[c]}));
  return d;
}

// A percentage with at least two significant digits and one decimal, trailing zeros trimmed: 0.0046, 0.1, 37.5.
std::string formatPercent(double fraction) {
  const double percent = fraction * 100.0;
  if (!(percent > 0)) return "0";
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(percent))), 1, 12);
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, percent);
  std::string s(text);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

CompareResult compareImages(const Image& actual, const Image& reference, const CompareOptions& options) {
  requireComparable(actual, reference);
  CompareResult r;
  r.totalPixels = actual.rgba.size() / 4;
  std::uint64_t sumSquares = 0;  // fits: 255^2 * 4 * 16384^2 < 2^47
  const std::uint8_t* a = actual.rgba.data();
  const std::uint8_t* b = reference.rgba.data();
  for (std::size_t i = 0; i < r.totalPixels; ++i, a += 4, b += 4) {
    const int pixelMax = pixelDifference(a, b, sumSquares);
    r.maxChannelDifference = std::max(r.maxChannelDifference, pixelMax);
    if (pixelMax > options.channelTolerance) ++r.differingPixels;
  }
  if (r.totalPixels > 0) {
    r.differingFraction = static_cast<double>(r.differingPixels) / static_cast<double>(r.totalPixels);
    r.rmse = std::sqrt(static_cast<double>(sumSquares) / (static_cast<double>(r.totalPixels) * 4.0));
  }
  r.psnr = r.rmse > 0 ? 20.0 * std::log10(255.0 / r.rmse) : std::numeric_limits<double>::infinity();
  r.matches = r.differingFraction <= options.maxDifferingFraction + kFractionEpsilon;
  return r;
}

Image makeDiffImage(const Image& actual, const Image& reference, const CompareOptions& options) {
  requireComparable(actual, reference);
  Image diff(actual.width, actual.height);
  const std::size_t pixels = diff.rgba.size() / 4;
  const int overRange = std::max(255 - options.channelTolerance, 1);
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint8_t* a = actual.rgba.data() + i * 4;
    const std::uint8_t* ref = reference.rgba.data() + i * 4;
    std::uint8_t* out = diff.rgba.data() + i * 4;
    const int d = pixelDifference(a, ref);
    if (d > options.channelTolerance) {
      // Brightness grows with the excess over tolerance, but even the smallest excess is clearly bright.
      const int excess = std::min(d - std::max(options.channelTolerance, 0), overRange);
      const int level = kOverMinLevel + (kOverMaxLevel - kOverMinLevel) * excess / overRange;
      out[0] = static_cast<std::uint8_t>(level);
      out[1] = 0;
      out[2] = static_cast<std::uint8_t>(level);
    } else if (d > 0) {
      out[0] = kWithinRed;
      out[1] = kWithinGreen;
      out[2] = 0;
    } else {
      // Rec. 709 luminance of the reference composited over black, so transparent areas read as background.
      const double luminance = (0.2126 * ref[0] + 0.7152 * ref[1] + 0.0722 * ref[2]) * (ref[3] / 255.0);
      const auto grey = static_cast<std::uint8_t>(kGreyBase + std::lround(kGreyContrast * luminance));
      out[0] = out[1] = out[2] = grey;
    }
    out[3] = 255;
  }
  return diff;
}

std::string formatCompareResult(const CompareResult& r, const CompareOptions& o) {
  char line[256];
  std::string text;
  text += "differing pixels: " + std::to_string(r.differingPixels) + " of " + std::to_string(r.totalPixels) + " (" +
          formatPercent(r.differingFraction) + "%) over tolerance " + std::to_string(o.channelTolerance) +
          " (allowed " + formatPercent(o.maxDifferingFraction) + "%)\n";
  text += "max channel difference: " + std::to_string(r.maxChannelDifference) + "\n";
  std::snprintf(line, sizeof line, "RMSE: %.2f\n", r.rmse);
  text += line;
  if (std::isinf(r.psnr)) {
    text += "PSNR: inf dB\n";
  } else {
    std::snprintf(line, sizeof line, "PSNR: %.1f dB\n", r.psnr);
    text += line;
  }
  text += std::string("result: ") + (r.matches ? "match" : "differ") + "\n";
  return text;
}

}  // namespace quatview
