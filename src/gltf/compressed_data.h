#pragma once
// Compressed glTF data decoded before the data checks and the conversion (gltf_document.h) read the
// document: each decoder writes plain bytes into a buffer and points the document's bufferViews and
// accessors at them, so decoded data goes through the same checks and the same accessor reader as data
// stored plain. Private to the loader. Each problem is an Issue at the extension's JSON pointer; none throws.
#include <cstdint>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/issues.h"
#include "gltf/load_options.h"
#include "gltf/model_source.h"

namespace quatview {

using BufferBytes = std::vector<std::optional<Bytes>>;  // buffers[i]'s bytes where they were read

// What the decoders may allocate together (taken from --limit file-bytes: what the file and its
// resources decompress to counts with them). Charged before each allocation.
struct DecodeBudget {
  std::uint64_t left = 0;
  bool charge(std::uint64_t bytes) {
    if (bytes > left) return false;
    left -= bytes;
    return true;
  }
};

// EXT_meshopt_compression: every bufferView with the extension is decoded (vertex or index codec, then
// its filter) from its source range into its own range of its buffer; a fallback buffer without a uri
// is made of zeros first, so it is never read from the file.
void decodeMeshoptViews(nlohmann::json& root, BufferBytes& buffers, DecodeBudget& budget, std::vector<Issue>& issues);

// KHR_draco_mesh_compression: every primitive with the extension is decoded by Draco; its attributes
// and indices are written as its accessors describe them (count, componentType, type, normalized) into
// a new buffer, and those accessors point at it.
void decodeDracoPrimitives(nlohmann::json& root, BufferBytes& buffers, const LoadLimits& limits, DecodeBudget& budget,
                           std::vector<Issue>& issues);

// EXT_texture_webp and KHR_texture_basisu: a texture's extension source replaces its `source` when
// quatview decodes it (WebP); a Basis Universal texture keeps its fallback `source`, with a warning.
void chooseTextureSources(nlohmann::json& root, std::vector<Issue>& issues);

}  // namespace quatview
