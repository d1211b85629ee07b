#include "image/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "image/flip.h"
#include "image/ssim.h"

namespace quatview {

namespace {

// As compare.cpp: "exactly at the allowed fraction" passes despite rounding.
constexpr double kFractionEpsilon = 1e-12;

// pixelmatch's anti-aliasing colour: a difference the allowance explains is drawn yellow in the diff.
constexpr std::array<std::uint8_t, 4> kAntiAliasedColour = {255, 255, 0, 255};

bool isBackground(const std::uint8_t* a, const std::uint8_t* b) { return a[3] == 0 && b[3] == 0; }

// pixelmatch's brightness: the YIQ luma of the pixel blended over white by its alpha.
double brightness(const std::uint8_t* p) {
  const double alpha = p[3] / 255.0;
  const auto blend = [alpha](std::uint8_t c) { return 255.0 + (c - 255.0) * alpha; };
  return blend(p[0]) * 0.29889531 + blend(p[1]) * 0.58662247 + blend(p[2]) * 0.11448223;
}

bool samePixel(const std::uint8_t* a, const std::uint8_t* b) {
  return a[0] == b[0] && a[1] == b[1] && a[2] == b[2] && a[3] == b[3];
}

// True when more than two of the (up to 8) neighbours of (x, y) are exactly its colour; a border pixel
// counts its missing neighbours as one such.
bool hasManySiblings(const Image& image, int x, int y) {
  int same = (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1) ? 1 : 0;
  const std::uint8_t* centre = image.pixel(x, y);
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, image.height - 1); ++ny)
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, image.width - 1); ++nx) {
      if ((nx != x || ny != y) && samePixel(centre, image.pixel(nx, ny)) && ++same > 2) return true;
    }
  return false;
}

// pixelmatch's anti-aliasing test (after Vysniauskas 2009): (x, y) of `image` lies on an edge when it has
// both a darker and a brighter neighbour and at most two neighbours of its own brightness, and the darkest
// or the brightest of them sits in a flat area (many identical neighbours) in both images.
bool antiAliased(const Image& image, const Image& other, int x, int y) {
  int same = (x == 0 || y == 0 || x == image.width - 1 || y == image.height - 1) ? 1 : 0;
  const double centre = brightness(image.pixel(x, y));
  double darkest = 0;
  double brightest = 0;
  int darkX = 0;
  int darkY = 0;
  int brightX = 0;
  int brightY = 0;
  for (int ny = std::max(y - 1, 0); ny <= std::min(y + 1, image.height - 1); ++ny)
    for (int nx = std::max(x - 1, 0); nx <= std::min(x + 1, image.width - 1); ++nx) {
      if (nx == x && ny == y) continue;
      const double delta = centre - brightness(image.pixel(nx, ny));
      if (delta == 0) {
        if (++same > 2) return false;
      } else if (delta < darkest) {
        darkest = delta;
        darkX = nx;
        darkY = ny;
      } else if (delta > brightest) {
        brightest = delta;
        brightX = nx;
        brightY = ny;
      }
    }
  if (darkest == 0 || brightest == 0) return false;
  return (hasManySiblings(image, darkX, darkY) && hasManySiblings(other, darkX, darkY)) ||
         (hasManySiblings(image, brightX, brightY) && hasManySiblings(other, brightX, brightY));
}

// compareImages' statistics over the pixels not masked, the allowance applied; marks the anti-aliased
// pixels in `antiAliasedMask` (one byte a pixel) when the allowance is on.
CompareResult pixelStatistics(const Image& actual, const Image& expected, const MetricOptions& options,
                              MetricResult& result, std::vector<std::uint8_t>& antiAliasedMask) {
  if (!options.antiAliasing && !options.maskBackground) return compareImages(actual, expected, options.pixel);
  CompareResult r;
  std::uint64_t sumSquares = 0;
  if (options.antiAliasing) antiAliasedMask.assign(actual.rgba.size() / 4, 0);
  for (int y = 0; y < actual.height; ++y)
    for (int x = 0; x < actual.width; ++x) {
      const std::uint8_t* a = actual.pixel(x, y);
      const std::uint8_t* b = expected.pixel(x, y);
      if (options.maskBackground && isBackground(a, b)) {
        ++result.maskedPixels;
        continue;
      }
      ++r.totalPixels;
      const int pixelMax = pixelDifference(a, b, sumSquares);
      r.maxChannelDifference = std::max(r.maxChannelDifference, pixelMax);
      if (pixelMax <= options.pixel.channelTolerance) continue;
      if (options.antiAliasing && (antiAliased(actual, expected, x, y) || antiAliased(expected, actual, x, y))) {
        ++result.antiAliasedPixels;
        antiAliasedMask[static_cast<std::size_t>(y) * static_cast<std::size_t>(actual.width) +
                        static_cast<std::size_t>(x)] = 1;
        continue;
      }
      ++r.differingPixels;
    }
  if (r.totalPixels > 0) {
    r.differingFraction = static_cast<double>(r.differingPixels) / static_cast<double>(r.totalPixels);
    r.rmse = std::sqrt(static_cast<double>(sumSquares) / (static_cast<double>(r.totalPixels) * 4.0));
  }
  r.psnr = r.rmse > 0 ? 20.0 * std::log10(255.0 / r.rmse) : std::numeric_limits<double>::infinity();
  r.matches = r.differingFraction <= options.pixel.maxDifferingFraction + kFractionEpsilon;
  return r;
}

// The mask of the pixels SSIM and FLIP leave out of their means (empty when nothing is masked).
std::vector<std::uint8_t> backgroundMask(const Image& actual, const Image& expected, bool maskBackground) {
  std::vector<std::uint8_t> mask;
  if (!maskBackground) return mask;
  mask.resize(actual.rgba.size() / 4);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = isBackground(actual.rgba.data() + i * 4, expected.rgba.data() + i * 4) ? 1 : 0;
  return mask;
}

std::string formatNumber(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

double defaultThreshold(Metric metric) {
  switch (metric) {
    case Metric::Ssim: return kDefaultSsimThreshold;
    case Metric::Flip: return kDefaultFlipThreshold;
    case Metric::Pixel: break;
  }
  return kDefaultMaxDifferingFraction;
}

MetricResult measure(const Image& actual, const Image& expected, const MetricOptions& options) {
  requireComparable(actual, expected);
  MetricResult result;
  result.metric = options.metric;
  result.antiAliasing = options.antiAliasing && options.metric == Metric::Pixel;
  result.maskBackground = options.maskBackground;
  MetricOptions applied = options;
  if (options.metric == Metric::Pixel && options.threshold) applied.pixel.maxDifferingFraction = *options.threshold;
  applied.antiAliasing = result.antiAliasing;
  result.pixelOptions = applied.pixel;
  std::vector<std::uint8_t> antiAliasedMask;
  result.pixel = pixelStatistics(actual, expected, applied, result, antiAliasedMask);
  switch (options.metric) {
    case Metric::Pixel: {
      result.threshold = applied.pixel.maxDifferingFraction;
      result.value = result.pixel.differingFraction;
      result.pass = result.pixel.matches;
      result.errorMap = makeDiffImage(actual, expected, applied.pixel);
      for (std::size_t i = 0; i < antiAliasedMask.size(); ++i)
        if (antiAliasedMask[i] != 0)
          std::copy(kAntiAliasedColour.begin(), kAntiAliasedColour.end(),
                    result.errorMap.rgba.begin() + static_cast<std::ptrdiff_t>(i * 4));
      break;
    }
    case Metric::Ssim: {
      result.threshold = options.threshold.value_or(kDefaultSsimThreshold);
      const SsimResult ssim =
          structuralSimilarity(actual, expected, backgroundMask(actual, expected, options.maskBackground));
      result.value = ssim.mean;
      result.pass = result.value >= result.threshold;
      result.errorMap = ssim.errorMap;
      break;
    }
    case Metric::Flip: {
      result.threshold = options.threshold.value_or(kDefaultFlipThreshold);
      const FlipResult flip = flipError(actual, expected, options.pixelsPerDegree,
                                        backgroundMask(actual, expected, options.maskBackground));
      result.value = flip.mean;
      result.pass = result.value <= result.threshold;
      result.errorMap = flip.errorMap;
      break;
    }
  }
  return result;
}

std::string formatMetricResult(const MetricResult& result) {
  std::string text;
  if (result.metric == Metric::Pixel) {
    text = formatCompareResult(result.pixel, result.pixelOptions);
    std::string notes;
    if (result.antiAliasing)
      notes += "anti-aliased pixels: " + std::to_string(result.antiAliasedPixels) + " not counted\n";
    if (result.maskBackground) notes += "background pixels: " + std::to_string(result.maskedPixels) + " left out\n";
    return text.insert(text.rfind("result: "), notes);
  }
  if (result.metric == Metric::Ssim)
    text += "SSIM: " + formatNumber("%.5f", result.value) + " (at least " + formatNumber("%g", result.threshold) +
            " passes)\n";
  else
    text += "FLIP: " + formatNumber("%.5f", result.value) + " (at most " + formatNumber("%g", result.threshold) +
            " passes)\n";
  if (result.maskBackground) text += "background pixels: " + std::to_string(result.maskedPixels) + " left out\n";
  text += "max channel difference: " + std::to_string(result.pixel.maxChannelDifference) + "\n";
  text += "RMSE: " + formatNumber("%.2f", result.pixel.rmse) + "\n";
  text += std::isinf(result.pixel.psnr) ? std::string("PSNR: inf dB\n")
                                        : "PSNR: " + formatNumber("%.1f", result.pixel.psnr) + " dB\n";
  text += std::string("result: ") + (result.pass ? "match" : "differ") + "\n";
  return text;
}

}  // namespace quatview
