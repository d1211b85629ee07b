#include "ibl/environment_cache.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace quatview {

namespace {

constexpr char kMagic[8] = {'Q', 'V', 'I', 'B', 'L', '\n', 0, 1};  // the last byte: the file format's version
constexpr std::uint32_t kByteOrder = 0x01020304u;                  // a file from another byte order is a miss
constexpr std::size_t kHeaderBytes = sizeof(kMagic) + 8 + std::size_t{5} * 4;  // magic, key, byte order, settings
constexpr std::size_t kIrradianceFloats = 27;

std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 14695981039346656037ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

std::size_t levelFloats(const PrefilterSettings& s, int level) {
  const std::size_t n = static_cast<std::size_t>(std::max(1, s.size >> level));
  return 6 * n * n * 3;
}

std::size_t totalFloats(const PrefilterSettings& s) {
  std::size_t floats = kIrradianceFloats;
  for (int l = 0; l < s.levels; ++l) floats += levelFloats(s, l);
  return floats;
}

std::array<std::int32_t, 4> settingsFields(const PrefilterSettings& s) {
  return {s.size, s.levels, s.samples, s.version()};
}

}  // namespace

std::string environmentCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return std::string(xdg) + "/quatview";  // relative values are invalid (XDG)
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::string(home) + "/.cache/quatview";
  return "";
}

std::uint64_t environmentCacheKey(const std::string& hdrBytes, const PrefilterSettings& settings) {
  const std::array<std::int32_t, 4> fields = settingsFields(settings);
  return fnv1a(hdrBytes.data(), hdrBytes.size(), fnv1a(fields.data(), sizeof(fields)));
}

std::string environmentCacheFileName(std::uint64_t key) {
  char name[32];
  std::snprintf(name, sizeof(name), "%016llx.qvibl", static_cast<unsigned long long>(key));
  return name;
}

std::uint64_t environmentCacheBytes(const PrefilterSettings& settings) {
  return kHeaderBytes + totalFloats(settings) * sizeof(float) + sizeof(std::uint64_t);
}

std::string encodeEnvironmentCache(const PrefilteredEnvironment& environment, const PrefilterSettings& settings,
                                   std::uint64_t key) {
  std::string out;
  out.reserve(environmentCacheBytes(settings));
  const auto put = [&out](const void* data, std::size_t size) { out.append(static_cast<const char*>(data), size); };
  put(kMagic, sizeof(kMagic));
  put(&key, sizeof(key));
  put(&kByteOrder, sizeof(kByteOrder));
  const std::array<std::int32_t, 4> fields = settingsFields(settings);
  put(fields.data(), sizeof(fields));
  for (const glm::vec3& c : environment.irradiance) put(&c[0], 3 * sizeof(float));
  for (const std::vector<float>& level : environment.levels) put(level.data(), level.size() * sizeof(float));
  const std::uint64_t checksum = fnv1a(out.data(), out.size());
  put(&checksum, sizeof(checksum));
  return out;
}

std::optional<PrefilteredEnvironment> decodeEnvironmentCache(const std::string& bytes,
                                                             const PrefilterSettings& settings, std::uint64_t key) {
  if (bytes.size() != environmentCacheBytes(settings)) return std::nullopt;
  const char* p = bytes.data();
  std::uint64_t storedKey = 0, checksum = 0;
  std::uint32_t byteOrder = 0;
  std::array<std::int32_t, 4> fields{};
  std::memcpy(&storedKey, p + sizeof(kMagic), sizeof(storedKey));
  std::memcpy(&byteOrder, p + sizeof(kMagic) + 8, sizeof(byteOrder));
  std::memcpy(fields.data(), p + sizeof(kMagic) + 12, sizeof(fields));
  std::memcpy(&checksum, p + bytes.size() - sizeof(checksum), sizeof(checksum));
  if (std::memcmp(p, kMagic, sizeof(kMagic)) != 0 || storedKey != key || byteOrder != kByteOrder ||
      fields != settingsFields(settings) || checksum != fnv1a(p, bytes.size() - sizeof(checksum))) {
    return std::nullopt;
  }
  std::vector<float> floats(totalFloats(settings));
  std::memcpy(floats.data(), p + kHeaderBytes, floats.size() * sizeof(float));
  if (!std::all_of(floats.begin(), floats.end(), [](float v) { return std::isfinite(v); })) return std::nullopt;
  PrefilteredEnvironment environment;
  environment.size = settings.size;
  for (std::size_t k = 0; k < 9; ++k) environment.irradiance[k] = {floats[3 * k], floats[3 * k + 1], floats[3 * k + 2]};
  std::size_t at = kIrradianceFloats;
  for (int l = 0; l < settings.levels; ++l) {
    const std::size_t count = levelFloats(settings, l);
    const auto begin = floats.begin() + static_cast<std::ptrdiff_t>(at);
    if (std::any_of(begin, begin + static_cast<std::ptrdiff_t>(count), [](float v) { return v < 0.0f; })) {
      return std::nullopt;
    }
    environment.levels.emplace_back(begin, begin + static_cast<std::ptrdiff_t>(count));
    at += count;
  }
  return environment;
}

bool makeCacheDirectories(const std::string& path) {
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string prefix = path.substr(0, slash);
    if (::mkdir(prefix.c_str(), 0700) != 0 && errno != EEXIST) return false;
    if (slash == std::string::npos) break;
  }
  struct stat status {};
  return ::stat(path.c_str(), &status) == 0 && S_ISDIR(status.st_mode);
}

}  // namespace quatview
