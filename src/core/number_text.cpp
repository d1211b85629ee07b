#include "core/number_text.h"

#include <charconv>
#include <cmath>

namespace quatview {

std::string numberText(double value) {
  if (value == 0 && std::signbit(value)) return "-0.0";  // "-0" would read back as the integer 0
  char text[64];
  const auto whole = std::isfinite(value) && value == std::floor(value) && std::abs(value) < 1e15;
  const auto result = whole ? std::to_chars(text, text + sizeof text, static_cast<long long>(value))
                            : std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

}  // namespace quatview
