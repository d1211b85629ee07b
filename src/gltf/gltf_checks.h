#pragma once
// The loader's pre-pass: the Khronos glTF-Validator's rules for what quatview reads, checked on the JSON
// document (and then on the bytes of its buffers and images) before it is converted (gltf_document.h).
// Private to the glTF reader: everything outside it sees only Issues.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/extensions.h"
#include "gltf/issues.h"
#include "gltf/model_source.h"
#include "scene/scene.h"

namespace quatview {

// What the structural checks decided besides their issues: facts of the checked document the builder
// trusts instead of checking again.
struct CheckedFacts {
  // Per material: drawn without its KHR_materials_diffuse_transmission, for a value its schema refuses
  // (QUATVIEW_DIFFUSE_TRANSMISSION_INVALID) or an extension its text excludes (_EXCLUDED).
  std::vector<bool> withoutDiffuseTransmission;
  bool drawsDiffuseTransmission(std::size_t material) const {
    return material >= withoutDiffuseTransmission.size() || !withoutDiffuseTransmission[material];
  }
};

// Checks the structure: JSON types, required properties, ranges, references, versions, extensions,
// buffer views and accessors against each other, nodes (matrix vs TRS, loops, parents), GLB rules.
CheckedFacts checkDocument(const nlohmann::json& root, bool binary, bool hasBinChunk, std::vector<Issue>& issues);

// Checks what needs the data: buffer sizes, sparse indices, index ranges, image formats against their
// MIME types. `buffers[i]`/`images[i]` are the bytes of buffers[i]/images[i] where they could be read.
void checkData(const nlohmann::json& root, const std::vector<std::optional<Bytes>>& buffers,
               const std::vector<std::optional<Bytes>>& images, std::vector<Issue>& issues);

// An integer as the checks read one: a JSON integer, or a number written with a fraction of zero (2.0)
// within double's exact range; asInt64 gives it as a signed 64-bit number, saturated (a huge value stays
// huge, never wraps).
bool isInteger(const nlohmann::json& v);
std::int64_t asInt64(const nlohmann::json& v);

// A componentType as the glTF JSON writes it (ComponentType holds the glTF numbers).
constexpr std::int64_t componentNumber(ComponentType type) { return static_cast<std::int64_t>(type); }

// glTF 3.6.2's accessor tables: bytes per component of a componentType, components per element of a
// type ("SCALAR" ... "MAT4"); 0 for a value glTF does not define.
std::size_t componentSize(std::int64_t componentType);
std::size_t componentCount(const std::string& type);

}  // namespace quatview
