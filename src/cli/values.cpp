#include "cli/values.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <sstream>

#include "core/number_text.h"
#include "core/rotation.h"
#include "image/image.h"

namespace quatview {

namespace {

// X,Y,Z scaled by a power of two that brings the largest component to [1, 2): the same direction, exact
// for every axis a float holds (so its rotation keeps its bits), and representable for one it does not
// (1e-300 would be 0 as a float, 1e300 infinite). nullopt for the zero axis.
std::optional<glm::dvec3> scaledAxis(const std::vector<double>& v) {
  const double largest = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (largest == 0) return std::nullopt;
  // Each component by ldexp: 2^1074 (for a subnormal 5e-324) is past the largest double as a factor.
  const int exponent = std::ilogb(largest);
  return glm::dvec3(std::ldexp(v[0], -exponent), std::ldexp(v[1], -exponent), std::ldexp(v[2], -exponent));
}

}  // namespace

std::vector<double> parseNumbers(Text flag, Text text, std::size_t count, const char* form) {
  std::vector<double> values;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw InputError("", flag, "\"" + text + "\" is not " + form + " (\"" + item + "\" is not a finite number)");
    values.push_back(v);
  }
  if (values.size() != count || (!text.empty() && text.back() == ','))
    throw InputError("", flag, "\"" + text + "\" is not " + form + " (" + std::to_string(count) + " numbers)");
  return values;
}

double parseNumberIn(Text flag, Text text, double low, double high) {
  const double v = parseNumbers(flag, text, 1, "a number")[0];
  if (v < low || v > high)
    throw InputError("", flag, text + " is out of range (" + numberText(low) + " to " + numberText(high) + ")");
  return v;
}

// The message quotes the text as given, so 2147483648 is never shown as -2147483648.
std::uint64_t parseWhole(Text flag, Text text, std::uint64_t low, std::uint64_t high, Text what) {
  std::uint64_t value = 0;
  const bool digits =
      !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!digits || result.ptr != text.data() + text.size() || result.ec != std::errc() || value < low || value > high)
    throw InputError("", flag,
                     "\"" + text + "\" is not " + (what.empty() ? "" : what + " ") + "a whole number from " +
                         std::to_string(low) + " to " + std::to_string(high));
  return value;
}

int parseCount(Text flag, Text text) { return static_cast<int>(parseWhole(flag, text, 1, 1000000)); }

std::uint64_t parseByteBudget(Text flag, Text text) {
  return parseWhole(flag, text, 1, std::numeric_limits<std::int64_t>::max());
}

void parseSize(Text flag, Text text, int& width, int& height) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw InputError("", flag, "\"" + text + "\" is not WxH (e.g. 512x512)");
  const auto dimension = [&](const std::string& item) {
    const bool digits =
        !item.empty() && std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
    const std::size_t first = item.find_first_not_of('0');
    const std::string significant = first == std::string::npos ? "0" : item.substr(first);
    if (!digits || significant.size() > 5 || std::stoi(significant) < 1 || std::stoi(significant) > kMaxImageDimension)
      throw InputError(
          "", flag,
          "\"" + text + "\" is not WxH with W and H whole numbers from 1 to " + std::to_string(kMaxImageDimension));
    return std::stoi(significant);
  };
  width = dimension(text.substr(0, x));
  height = dimension(text.substr(x + 1));
}

void parseShard(Text flag, Text text, int& index, int& total) {
  const auto slash = text.find('/');
  const std::string form = "\"" + text + "\" is not K/N (e.g. 2/3: the second of three shares)";
  if (slash == std::string::npos) throw InputError("", flag, form);
  const std::string k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto digits = [](const std::string& item) {
    return !item.empty() && item.size() <= 7 &&
           std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (!digits(k) || !digits(n)) throw InputError("", flag, form);
  index = std::stoi(k);
  total = std::stoi(n);
  if (total < 1 || total > 1000000 || index < 1 || index > total)
    throw InputError("", flag, "\"" + text + "\" needs 1 <= K <= N <= 1000000 (shards count from 1)");
}

glm::quat parseOrientation(Text flag, Text text, std::vector<std::string>& warnings) {
  const auto v = parseNumbers(flag, text, 4, "W,X,Y,Z");
  const double largest = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2]), std::abs(v[3])});
  if (largest == 0) throw InputError("", flag, "\"" + text + "\" is a zero quaternion, which is no rotation");
  // A quaternion of any size is a direction: one far from unit length (below normalizedRotation's
  // cut-off, or past a float's range: 1e-30 would be 0 as a float, 1e39 infinite) is scaled by a power of
  // two before it is a float. That changes no bit of the normalised result, and a quaternion near unit
  // length keeps its own path (unitRotation leaves it as given).
  const int exponent = largest < 0x1p-20 || largest > 0x1p20 ? std::ilogb(largest) : 0;
  std::array<float, 4> scaled{};
  double squares = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double x = std::ldexp(v[i], -exponent);
    squares += x * x;
    scaled[i] = static_cast<float>(x);
  }
  const glm::quat q(scaled[0], scaled[1], scaled[2], scaled[3]);
  const auto unit = unitRotation(q);  // never empty: its largest component is at least 2^-20
  const double norm = std::ldexp(std::sqrt(squares), exponent);
  if (std::abs(norm - 1.0) > 1e-6) {
    // Six decimals while they show the norm, else its shortest text (1e-30).
    const std::string normText = norm >= 1e-3 && norm < 1e15 ? std::to_string(norm) : numberText(norm);
    warnings.push_back(flag + " " + text + " has norm " + normText + "; normalised to " + formatWxyz(*unit));
  }
  return *unit;
}

glm::quat parseAxisAngle(Text flag, Text text) {
  const auto v = parseNumbers(flag, text, 4, "X,Y,Z,DEG");
  const auto axis = scaledAxis(v);
  if (!axis) throw InputError("", flag, "\"" + text + "\" has a zero axis");
  // A float holds the angle in radians up to about 1e38; no turn needs more than 360 degrees.
  if (std::abs(v[3]) > 1e30) throw InputError("", flag, "\"" + text + "\": the angle is out of range (-1e30 to 1e30)");
  return rotationFromAxisAngle(glm::vec3(*axis), static_cast<float>(v[3] * M_PI / 180.0));
}

glm::vec3 parseDirection(Text flag, Text text) {
  const auto v = parseNumbers(flag, text, 3, "X,Y,Z");
  const auto axis = scaledAxis(v);
  if (!axis) throw InputError("", flag, "\"" + text + "\" is a zero axis");
  return glm::normalize(glm::vec3(*axis));
}

glm::quat upAxisRotation(UpAxis axis) {
  const float quarter = static_cast<float>(M_PI / 2);
  switch (axis) {
    case UpAxis::PlusY: break;
    case UpAxis::MinusY: return glm::angleAxis(2 * quarter, glm::vec3(0, 0, 1));
    case UpAxis::PlusZ: return glm::angleAxis(-quarter, glm::vec3(1, 0, 0));
    case UpAxis::MinusZ: return glm::angleAxis(quarter, glm::vec3(1, 0, 0));
    case UpAxis::PlusX: return glm::angleAxis(quarter, glm::vec3(0, 0, 1));
    case UpAxis::MinusX: return glm::angleAxis(-quarter, glm::vec3(0, 0, 1));
  }
  return glm::quat(1, 0, 0, 0);
}

std::string parseNonEmpty(Text flag, Text text, const char* what) {
  if (text.empty()) throw InputError("", flag, std::string("needs ") + what);
  return text;
}

bool isFramePattern(Text pattern) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j >= pattern.size() || pattern[j] != 'd' || j - i > 4) return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

std::string lowerExtension(Text path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
}

}  // namespace quatview
