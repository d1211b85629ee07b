#include "commands/scene_cache.h"

#include <climits>
#include <cstdlib>

#include "commands/commands.h"
#include "core/files.h"

namespace quatview {

std::string fileIdentityKey(const std::string& path) {
  const std::optional<FileVersion> version = FileVersion::ofPath(path);
  char canonical[PATH_MAX];
  if (!version || !::realpath(path.c_str(), canonical)) return "";
  return std::string(canonical) + '\n' + std::to_string(version->id.device) + ':' + std::to_string(version->id.inode) +
         ':' + std::to_string(version->size) + ':' + std::to_string(version->modifiedNs);
}

std::uint64_t approximateBytes(const Scene& scene) {
  std::uint64_t bytes = 0;
  for (const Mesh& mesh : scene.meshes)
    for (const Primitive& primitive : mesh.primitives) {
      for (const VertexStream& stream : primitive.streams) bytes += stream.values.size() * sizeof(float);
      bytes += primitive.indices.size() * sizeof(std::uint32_t);
      for (const MorphTarget& target : primitive.targets)
        bytes += (target.position.size() + target.normal.size() + target.tangent.size()) * sizeof(glm::vec3);
    }
  for (const Texture& texture : scene.textures) bytes += texture.rgba.size();
  for (const Animation& animation : scene.animations)
    for (const AnimationSampler& sampler : animation.samplers)
      bytes += (sampler.times.size() + sampler.values.size()) * sizeof(float);
  return bytes;
}

namespace {

// The load options as text: every field that changes what is loaded.
std::string loadOptionsKey(const LoadOptions& load) {
  std::string key = std::string(load.strict ? "strict" : "lenient") + "\nscene=" + load.scene;
  for (const std::string& dir : load.resourceDirs) key += "\nresource-dir=" + dir;
  for (const LoadLimit& limit : loadLimitTable())
    key += std::string("\n") + limit.name + "=" + std::to_string(load.limits.*(limit.field));
  return key;
}

std::uint64_t environmentBytes(const PrefilteredEnvironment& environment) {
  std::uint64_t bytes = 0;
  for (const auto& level : environment.levels) bytes += level.size() * sizeof(float);
  return bytes;
}

}  // namespace

std::shared_ptr<const LoadedScene> ModelCache::load(const std::string& path, const LoadOptions& options) {
  const std::string identity = fileIdentityKey(path);
  const std::string key = identity + '\n' + loadOptionsKey(options);
  if (!identity.empty())
    if (auto kept = cache_.find(key)) return kept;
  auto loaded = std::make_shared<const LoadedScene>(loadModelWithWarnings(path, options));
  if (!identity.empty()) cache_.insert(key, loaded, approximateBytes(loaded->scene));
  return loaded;
}

std::shared_ptr<const PrefilteredEnvironment> EnvironmentCache::load(const EnvironmentSource& source) {
  if (source.kind != EnvironmentSource::Kind::HdrFile) return loadEnvironment(source);  // the studio, or none
  const std::string key = fileIdentityKey(source.path);
  if (!key.empty())
    if (auto kept = cache_.find(key)) return kept;
  auto environment = loadEnvironment(source);
  if (!key.empty() && environment) cache_.insert(key, environment, environmentBytes(*environment));
  return environment;
}

}  // namespace quatview
