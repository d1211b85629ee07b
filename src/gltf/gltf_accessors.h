#pragma once
// Reading the document's (gltf_document.h) accessors, every element checked against its buffer view and buffer
// before it is read. Private to the loader's files (gltf_*.cpp), which are the only ones that include
// tiny_gltf.h.
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace quatview {

// "meshes[2]"
std::string indexed(const char* array, int index);
std::string componentTypeName(int type);  // "UNSIGNED_SHORT"
std::string typeName(int type);           // "VEC3"

class AccessorReader {
 public:
  AccessorReader(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  [[noreturn]] void fail(const std::string& where, const std::string& reason) const;

  const tinygltf::Accessor& accessorAt(int index, const std::string& where) const;
  // The accessor's elements as floats, `count * components` of them: normalised integers mapped as
  // glTF 3.11 says, other integers as their values. `types` lists the accepted accessor types (the
  // first decides nothing; any listed is read) and `componentTypes` the accepted component types;
  // `requireNormalizedInts` refuses integer components that are not normalised. Sparse storage applied.
  std::vector<float> readFloats(int accessorIndex, const std::vector<int>& types,
                                const std::vector<int>& componentTypes, bool requireNormalizedInts,
                                const std::string& where) const;
  std::vector<std::uint32_t> readIndices(int accessorIndex, const std::string& where) const;

 private:
  // The bytes of one accessor element `i` are at data + i * stride, for i < count.
  struct ElementSpan {
    const unsigned char* data = nullptr;
    std::size_t stride = 0;
  };
  ElementSpan checkedSpan(int bufferViewIndex, std::size_t byteOffset, std::size_t count, std::size_t elementSize,
                          bool useViewStride, const std::string& owner, const std::string& where) const;
  void applySparse(const tinygltf::Accessor& accessor, int accessorIndex, std::size_t components,
                   std::vector<float>& out, const std::string& where) const;

  const std::string& path_;
  const tinygltf::Model& model_;
};

}  // namespace quatview
