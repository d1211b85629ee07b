#pragma once
// The checked JSON document as a tinygltf::Model, the typed document the builder reads. Filled from the
// one nlohmann parse the pre-pass checked (gltf_checks.h), never from text: tinygltf's own parser is not
// used. Every property holds what tinygltf 2.7 would give it (its defaults where the file has none:
// -1 for a missing index, mode 4, the sampler's 10497 wraps, glTF's material factors; matrix and
// TRS empty when absent); "extensions" become tinygltf::Value; "extras" are not read. Private to the
// loader's files, which are the only ones that include tiny_gltf.h.
#include <vector>

#include <tiny_gltf.h>
#include <nlohmann/json.hpp>

#include "gltf/model_source.h"

namespace quatview {

// The model of `root`, which checkDocument found without errors. `buffers[i]` are the bytes of
// buffers[i] (their byteLength long), moved into the model's buffers, not copied. Images get their
// name, uri, mimeType and bufferView; their pixels are the loader's to decode. No error path: a value of
// an unexpected type (which the pre-pass refuses) reads as absent.
tinygltf::Model documentModel(const nlohmann::json& root, std::vector<Bytes> buffers);

}  // namespace quatview
