// EXT_texture_webp and KHR_texture_basisu: which image a texture is drawn from.
#include <string>

#include "gltf/compressed_data.h"

namespace quatview {

void chooseTextureSources(nlohmann::json& root, std::vector<Issue>& issues) {
  const auto textures = root.find("textures");
  const auto images = root.find("images");
  if (textures == root.end() || !textures->is_array()) return;
  const std::size_t imageCount = images != root.end() && images->is_array() ? images->size() : 0;
  for (std::size_t i = 0; i < textures->size(); ++i) {
    nlohmann::json& texture = (*textures)[i];
    if (!texture.is_object() || !texture.contains("extensions") || !texture["extensions"].is_object()) continue;
    const nlohmann::json& extensions = texture["extensions"];
    const std::string pointer = "/textures/" + std::to_string(i);
    if (const auto webp = extensions.find("EXT_texture_webp"); webp != extensions.end()) {
      const auto source = webp->is_object() ? webp->find("source") : webp->end();
      if (source != webp->end() && source->is_number_unsigned() && source->get<std::uint64_t>() < imageCount) {
        texture["source"] = *source;  // preferred over the fallback
        continue;
      }
      issues.push_back({Severity::Error, "UNRESOLVED_REFERENCE", pointer + "/extensions/EXT_texture_webp/source",
                        "does not name one of the file's images", true});
    }
    if (extensions.contains("KHR_texture_basisu"))
      issues.push_back({Severity::Warning, "QUATVIEW_BASISU_FALLBACK", pointer + "/extensions/KHR_texture_basisu",
                        texture.contains("source")
                            ? "a KTX2 (Basis Universal) texture, which quatview cannot decode: drawn from its "
                              "fallback source images[" +
                                  texture["source"].dump() + "]"
                            : "a KTX2 (Basis Universal) texture without a fallback source: drawn without it",
                        false});
  }
}

}  // namespace quatview
