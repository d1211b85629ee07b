// The reference for `quatview info`'s speed and memory: a bare tinygltf parse of a .glb or .gltf in its
// own process, with tinygltf's own image loader (stb_image) and file access, nothing checked or
// converted. Prints what it read so the work cannot be skipped. Built by `cmake --build build --target
// tinygltf_parse`; run by bench/scaling.py and bench/goals.sh.
#include <cstdio>
#include <string>

#include <tiny_gltf.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tinygltf_parse FILE.glb|FILE.gltf\n");
    return 2;
  }
  const std::string path = argv[1];
  tinygltf::Model model;
  tinygltf::TinyGLTF gltf;
  std::string error, warning;
  const bool binary = path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
  const bool ok = binary ? gltf.LoadBinaryFromFile(&model, &error, &warning, path)
                         : gltf.LoadASCIIFromFile(&model, &error, &warning, path);
  if (!ok) {
    std::fprintf(stderr, "tinygltf_parse: %s: %s\n", path.c_str(), error.c_str());
    return 2;
  }
  std::size_t bufferBytes = 0, imageBytes = 0;
  for (const tinygltf::Buffer& buffer : model.buffers) bufferBytes += buffer.data.size();
  for (const tinygltf::Image& image : model.images) imageBytes += image.image.size();
  std::printf("%zu meshes, %zu accessors, %zu buffer bytes, %zu images (%zu decoded bytes)\n", model.meshes.size(),
              model.accessors.size(), bufferBytes, model.images.size(), imageBytes);
  return 0;
}
