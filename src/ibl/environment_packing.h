#pragma once
// RGB9E5, the shared-exponent format of GL_RGB9_E5 (EXT_texture_shared_exponent): how the baked studio
// environment is stored in the binary, 4 bytes a texel with 9 bits of mantissa per channel.
#include <cstdint>

#include <glm/glm.hpp>

namespace quatview {

// The largest value RGB9E5 holds: (511 / 512) * 2^16.
inline constexpr float kMaxRgb9e5 = 65408.0f;

// Rounds to nearest, as the extension's pseudo-code; negative values become 0.
std::uint32_t packRgb9e5(const glm::vec3& rgb);
glm::vec3 unpackRgb9e5(std::uint32_t packed);

}  // namespace quatview
