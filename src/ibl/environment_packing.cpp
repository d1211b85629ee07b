#include "ibl/environment_packing.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace quatview {

namespace {
constexpr int kMantissaBits = 9, kBias = 15;
}  // namespace

std::uint32_t packRgb9e5(const glm::vec3& rgb) {
  const glm::vec3 c = glm::clamp(rgb, glm::vec3(0.0f), glm::vec3(kMaxRgb9e5));
  const float largest = std::max({c.r, c.g, c.b});
  int exponent = std::max(-kBias - 1, static_cast<int>(std::floor(std::log2(std::max(largest, 1e-30f))))) + 1 + kBias;
  if (std::floor(largest / std::ldexp(1.0f, exponent - kBias - kMantissaBits) + 0.5f) == 512.0f) ++exponent;
  const float scale = std::ldexp(1.0f, exponent - kBias - kMantissaBits);
  const auto mantissa = [scale](float v) { return static_cast<std::uint32_t>(std::floor(v / scale + 0.5f)); };
  return mantissa(c.r) | mantissa(c.g) << 9u | mantissa(c.b) << 18u | static_cast<std::uint32_t>(exponent) << 27u;
}

glm::vec3 unpackRgb9e5(std::uint32_t packed) {
  // 2^(e - 24) for the 32 exponents, so decoding the baked studio costs a table read, not an ldexp.
  static const std::array<float, 32> scales = [] {
    std::array<float, 32> table{};
    for (int e = 0; e < 32; ++e) table[e] = std::ldexp(1.0f, e - kBias - kMantissaBits);
    return table;
  }();
  const float scale = scales[packed >> 27u];
  return glm::vec3(static_cast<float>(packed & 511u), static_cast<float>((packed >> 9u) & 511u),
                   static_cast<float>((packed >> 18u) & 511u)) *
         scale;
}

}  // namespace quatview
