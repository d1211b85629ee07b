#pragma once
// The on-disk cache of prefiltered user environments: one file per (.hdr bytes, settings), named by a
// hash of both, written atomically, and read back only when every check passes (exact size, magic,
// key, settings, checksum, finite non-negative values); anything else is a miss.
#include <cstdint>
#include <optional>
#include <string>

#include "ibl/environment.h"

namespace quatview {

// $XDG_CACHE_HOME/quatview when that is an absolute path, else $HOME/.cache/quatview; "" when neither.
std::string environmentCacheDir();

// FNV-1a (64-bit) over the settings and the file's bytes.
std::uint64_t environmentCacheKey(const std::string& hdrBytes, const PrefilterSettings& settings);
std::string environmentCacheFileName(std::uint64_t key);  // 16 hex digits + ".qvibl"

// The exact size of a cache file for `settings`.
std::uint64_t environmentCacheBytes(const PrefilterSettings& settings);
std::string encodeEnvironmentCache(const PrefilteredEnvironment& environment, const PrefilterSettings& settings,
                                   std::uint64_t key);
std::optional<PrefilteredEnvironment> decodeEnvironmentCache(const std::string& bytes,
                                                             const PrefilterSettings& settings, std::uint64_t key);

// mkdir -p with mode 0700; false when `path` is not a directory afterwards.
bool makeCacheDirectories(const std::string& path);

}  // namespace quatview
