#include "gltf/load_options.h"

namespace quatview {

const std::vector<LoadLimit>& loadLimitTable() {
  static const std::vector<LoadLimit> table = {
      {"file-bytes", &LoadLimits::fileBytes, "bytes of the model file, and of all the files it names together"},
      {"json-bytes", &LoadLimits::jsonBytes, "bytes of the JSON text (a .gltf, or a .glb's JSON chunk)"},
      {"extras-bytes", &LoadLimits::extrasBytes, "bytes of JSON under every \"extras\" together"},
      {"vertices", &LoadLimits::vertices,
       "vertices read over all primitives (an accessor shared by several counts at every use), and an "
       "instanced node's vertices once per instance"},
      {"indices", &LoadLimits::indices, "index elements read over all primitives, counted the same way"},
      {"triangles", &LoadLimits::triangles,
       "triangles drawn (strips and fans expanded), once per drawing node and instance"},
      {"draw-calls", &LoadLimits::drawCalls, "primitives drawn, once per node that draws them and instance"},
      {"image-bytes", &LoadLimits::imageBytes, "decoded image bytes, and every converted copy a texture needs"},
  };
  return table;
}

}  // namespace quatview
