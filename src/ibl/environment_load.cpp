// loadEnvironment: the baked studio, no light, or a user .hdr through the cache (environment.h).
#include <exception>

#include "core/files.h"
#include "ibl/environment.h"
#include "ibl/environment_baked.h"
#include "ibl/environment_cache.h"
#include "ibl/environment_hdr.h"
#include "ibl/environment_packing.h"

namespace quatview {

namespace {

std::shared_ptr<const PrefilteredEnvironment> decodeStudio() {
  auto studio = std::make_shared<PrefilteredEnvironment>();
  studio->size = baked::kStudioSize;
  std::size_t texel = 0;
  for (int l = 0; l < baked::kStudioLevels; ++l) {
    const std::size_t n = static_cast<std::size_t>(std::max(1, baked::kStudioSize >> l));
    std::vector<float>& level = studio->levels.emplace_back(6 * n * n * 3);
    for (std::size_t i = 0; i < level.size(); i += 3) {
      const glm::vec3 v = unpackRgb9e5(baked::kStudioTexels[texel++]);
      level[i] = v.r, level[i + 1] = v.g, level[i + 2] = v.b;
    }
  }
  for (std::size_t k = 0; k < 9; ++k) {
    const float* c = &baked::kStudioIrradiance[3 * k];
    studio->irradiance[k] = {c[0], c[1], c[2]};
  }
  return studio;
}

// A user .hdr: valid and within budget (checked even when cached), then cached or prefiltered.
std::shared_ptr<const PrefilteredEnvironment> loadHdr(const std::string& path, const EnvironmentLoadOptions& options) {
  const std::string bytes = readRegularFile(path, maxRadianceHdrBytes(options.maxPixels));
  inspectRadianceHdr(bytes, path, options.maxPixels);
  const PrefilterSettings& settings = options.settings;
  const std::uint64_t key = environmentCacheKey(bytes, settings);
  const std::string dir = !options.useCache ? "" : options.cacheDir.empty() ? environmentCacheDir() : options.cacheDir;
  const std::string cacheFile = dir.empty() ? "" : dir + "/" + environmentCacheFileName(key);
  if (!cacheFile.empty()) {
    try {
      if (auto cached =
              decodeEnvironmentCache(readRegularFile(cacheFile, environmentCacheBytes(settings)), settings, key)) {
        return std::make_shared<const PrefilteredEnvironment>(std::move(*cached));
      }
    } catch (const std::exception&) {  // missing, not a regular file, too large: a miss
    }
  }
  auto environment = std::make_shared<const PrefilteredEnvironment>(
      prefilterEnvironment(decodeRadianceHdr(bytes, path, options.maxPixels), settings));
  if (!cacheFile.empty() && makeCacheDirectories(dir)) {
    try {
      writeFileAtomically(cacheFile, encodeEnvironmentCache(*environment, settings, key));
    } catch (const std::exception&) {  // a full disk or a read-only cache only costs the next run the work
    }
  }
  return environment;
}

}  // namespace

std::shared_ptr<const PrefilteredEnvironment> studioEnvironment() {
  static const std::shared_ptr<const PrefilteredEnvironment> studio = decodeStudio();
  return studio;
}

SheenEnvironment sheenEnvironment(const PrefilteredEnvironment& environment) {
  if (&environment != studioEnvironment().get()) return prefilterSheen(environment);
  SheenEnvironment sheen;
  sheen.size = baked::kStudioSheenSize;
  std::size_t texel = 0;
  for (int l = 0; l < baked::kStudioLevels; ++l) {
    const std::size_t n = static_cast<std::size_t>(std::max(1, baked::kStudioSheenSize >> l));
    std::vector<float>& level = sheen.levels.emplace_back(6 * n * n * 3);
    for (std::size_t i = 0; i < level.size(); i += 3) {
      const glm::vec3 v = unpackRgb9e5(baked::kStudioSheenTexels[texel++]);
      level[i] = v.r, level[i + 1] = v.g, level[i + 2] = v.b;
    }
  }
  return sheen;
}

const std::vector<float>& bakedBrdfLookupTable() {
  static const std::vector<float> table(baked::kBrdfLut, baked::kBrdfLut + baked::kBrdfLutFloats);
  return table;
}

const std::vector<float>& bakedDiffuseFresnelTable() {
  static const std::vector<float> table(baked::kDiffuseFresnel, baked::kDiffuseFresnel + kBrdfLutSize);
  return table;
}

const std::vector<float>& bakedSheenAlbedoTable() {
  static const std::vector<float> table(baked::kSheenAlbedo,
                                        baked::kSheenAlbedo + std::size_t{kBrdfLutSize} * kBrdfLutSize);
  return table;
}

std::shared_ptr<const PrefilteredEnvironment> loadEnvironment(const EnvironmentSource& source,
                                                              const EnvironmentLoadOptions& options) {
  switch (source.kind) {
    case EnvironmentSource::Kind::Studio: return studioEnvironment();
    case EnvironmentSource::Kind::None: return nullptr;
    case EnvironmentSource::Kind::HdrFile: break;
  }
  return loadHdr(source.path, options);
}

}  // namespace quatview
