#pragma once
// The models and image lights a render session has loaded, kept for the next job that names the same
// file: keyed by the file's canonical path, its identity (device, inode, size, modification time: an
// edited file is loaded again) and, for a model, the load options. Bounded LRU caches (lru_cache.h).
#include <cstdint>
#include <memory>
#include <string>

#include "commands/lru_cache.h"
#include "gltf/gltf_loader.h"
#include "ibl/environment.h"

namespace quatview {

inline constexpr std::size_t kMaxCachedModels = 16;
inline constexpr std::uint64_t kMaxCachedModelBytes = std::uint64_t{512} << 20;
inline constexpr std::size_t kMaxCachedEnvironments = 4;
inline constexpr std::uint64_t kMaxCachedEnvironmentBytes = std::uint64_t{256} << 20;

// The key of a file as it is now: canonical path, device, inode, size and modification time (ns); "" when
// it cannot be stat'ed (the loader then reports why).
std::string fileIdentityKey(const std::string& path);

// What a loaded scene holds in memory, roughly: its vertex streams, indices, morph targets, decoded
// textures and animation samplers (what bounds the cache; the small structs are not counted).
std::uint64_t approximateBytes(const Scene& scene);

class ModelCache {
 public:
  ModelCache(std::size_t maxEntries = kMaxCachedModels, std::uint64_t maxBytes = kMaxCachedModelBytes)
      : cache_(maxEntries, maxBytes) {}
  // The model at `path` loaded with `load`: the kept one while the file is unchanged, else loaded now
  // (its warnings printed). Throws InputError.
  std::shared_ptr<const LoadedScene> load(const std::string& path, const LoadOptions& load);
  const LruCache<LoadedScene>& entries() const { return cache_; }

 private:
  LruCache<LoadedScene> cache_;
};

class EnvironmentCache {
 public:
  EnvironmentCache(std::size_t maxEntries = kMaxCachedEnvironments, std::uint64_t maxBytes = kMaxCachedEnvironmentBytes)
      : cache_(maxEntries, maxBytes) {}
  // loadEnvironment(source) (ibl/environment.h), a user .hdr kept while the file is unchanged.
  std::shared_ptr<const PrefilteredEnvironment> load(const EnvironmentSource& source);

 private:
  LruCache<PrefilteredEnvironment> cache_;
};

}  // namespace quatview
