#pragma once
// The bytes a glTF model is made of, read so that a hostile file cannot reach outside its folder, block,
// or allocate past a budget: the model file (a .gltf, or a .glb's container parsed chunk by chunk) and
// every file its URIs name.
#include <optional>
#include <string>
#include <vector>

#include "gltf/issues.h"
#include "gltf/load_options.h"

namespace quatview {

using Bytes = std::vector<unsigned char>;

struct ModelFile {
  bool binary = false;        // a .glb (by its magic, whatever the extension)
  std::string json;           // the JSON text (a GLB's JSON chunk)
  std::optional<Bytes> bin;   // a GLB's BIN chunk, when it has one
  std::vector<Issue> issues;  // problems of the GLB container that still let it be read
};

// Reads the model file: a regular file only, within limits.fileBytes and limits.jsonBytes; "-" is standard
// input, read whole within limits.fileBytes before it is parsed. Throws InputError naming the file and the
// place ("glb header", "glb chunk 1") for what cannot be read.
ModelFile readModelFile(const std::string& path, const LoadLimits& limits);

// Where a relative URI of the model leads, or why it may not be followed. The URI is percent-decoded;
// schemes (file:, http:, ...) and absolute paths are refused; the path is resolved against the model's
// folder, then against each resource folder in turn, and the first that exists is taken; it must lie,
// with every symlink followed, inside the model's folder or a resource folder. A model read from standard
// input ("-") has no folder: only data: URIs (and a GLB's BIN chunk) can give it bytes.
struct ResolvedUri {
  std::string file;    // the resolved path, when allowed and found
  std::string reason;  // otherwise why not (no file name outside the allowed folders is revealed)
};
ResolvedUri resolveUri(const std::string& modelPath, const std::string& uri,
                       const std::vector<std::string>& resourceDirs);

// The bytes of a "data:" URI (base64 or percent-encoded); nullopt with `reason` set when malformed.
std::optional<Bytes> decodeDataUri(const std::string& uri, std::string& mimeType, std::string& reason);

// A long URI or library message cut to `limit` characters (middle elided), so a message stays one short line.
std::string shortened(const std::string& text, std::size_t limit = 80);

}  // namespace quatview
