#pragma once
// What a load may read and spend. Every budget is checked before the memory is allocated; each can be
// raised on the command line with `--limit NAME=N` (docs/CLI.md lists them with their defaults).
#include <cstdint>
#include <string>
#include <vector>

namespace quatview {

struct LoadLimits {
  std::uint64_t fileBytes = std::uint64_t{1} << 30;     // the model file, and all the files it names together
  std::uint64_t jsonBytes = std::uint64_t{64} << 20;    // the JSON text (a .gltf, or a GLB's JSON chunk)
  std::uint64_t extrasBytes = std::uint64_t{1} << 20;   // JSON text under every "extras" together
  std::uint64_t vertices = std::uint64_t{8} << 20;      // vertices read, over all primitives (a shared accessor
                                                        // counts at every use; an instanced node's once more
                                                        // per instance)
  std::uint64_t indices = std::uint64_t{24} << 20;      // index elements read, counted the same way
  std::uint64_t triangles = std::uint64_t{8} << 20;     // triangles drawn (after strips and fans are expanded),
                                                        // every instance's
  std::uint64_t drawCalls = std::uint64_t{1} << 16;     // primitives drawn, once per node that draws them
                                                        // and per instance
  std::uint64_t imageBytes = std::uint64_t{256} << 20;  // decoded image bytes, every copy made counted
};

// One row of the table behind --limit; the default is the field's value in a default LoadLimits.
struct LoadLimit {
  const char* name;  // as in --limit NAME=N
  std::uint64_t LoadLimits::*field;
  const char* what;  // for --help and docs/CLI.md
};
const std::vector<LoadLimit>& loadLimitTable();

struct LoadOptions {
  std::vector<std::string> resourceDirs;  // --resource-dir: folders besides the model's own that URIs may name
  bool strict = false;                    // --strict: refuse a file with warnings too
  std::string scene;                      // --scene N|NAME: which glTF scene to draw; "" the file's default
  LoadLimits limits;
};

}  // namespace quatview
