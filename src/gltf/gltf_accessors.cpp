#include "gltf/gltf_accessors.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace quatview {
namespace {

// Converts one stored component to float, applying the glTF rules for normalized integers.
float componentToFloat(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const auto v = static_cast<float>(*p);  // every 8- and 16-bit integer is exact in a float
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const auto v = static_cast<float>(static_cast<signed char>(*p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t u;
      std::memcpy(&u, p, 2);
      const auto v = static_cast<float>(u);
      return normalized ? v / 65535.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t i;
      std::memcpy(&i, p, 2);
      const auto v = static_cast<float>(i);
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    default: {  // UNSIGNED_INT: not allowed for float attributes, callers reject it first
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return static_cast<float>(v);
    }
  }
}

std::uint32_t componentToIndex(const unsigned char* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

}  // namespace

std::string indexed(const char* array, int index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

std::string componentTypeName(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return std::to_string(type);
  }
}

std::string typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return std::to_string(type);
  }
}

void AccessorReader::fail(const std::string& where, const std::string& reason) const {
  throw InputError(path_, where, reason);
}

const tinygltf::Accessor& AccessorReader::accessorAt(int index, const std::string& where) const {
  if (index < 0 || static_cast<std::size_t>(index) >= model_.accessors.size())
    fail(where, "accessor index " + std::to_string(index) + " is out of range (the file has " +
                    std::to_string(model_.accessors.size()) + " accessors)");
  return model_.accessors[index];
}

AccessorReader::ElementSpan AccessorReader::checkedSpan(int bufferViewIndex, std::size_t byteOffset, std::size_t count,
                                                        std::size_t elementSize, bool useViewStride,
                                                        const std::string& owner, const std::string& where) const {
  if (bufferViewIndex < 0 || static_cast<std::size_t>(bufferViewIndex) >= model_.bufferViews.size())
    fail(where, owner + ": bufferView " + std::to_string(bufferViewIndex) + " is out of range (the file has " +
                    std::to_string(model_.bufferViews.size()) + ")");
  const tinygltf::BufferView& view = model_.bufferViews[bufferViewIndex];
  const std::string viewName = indexed("bufferViews", bufferViewIndex);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model_.buffers.size())
    fail(where, viewName + ": buffer " + std::to_string(view.buffer) + " is out of range");
  const tinygltf::Buffer& buffer = model_.buffers[view.buffer];
  const std::size_t bufferSize = buffer.data.size();
  if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
    fail(where, viewName + " (bytes " + std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                    ") runs past the end of " + indexed("buffers", view.buffer) + " (" + std::to_string(bufferSize) +
                    " bytes)");
  // Sparse storage is always tightly packed; vertex attributes may be interleaved.
  const std::size_t stride = useViewStride && view.byteStride > 0 ? view.byteStride : elementSize;
  if (stride < elementSize)
    fail(where, viewName + ": byteStride " + std::to_string(stride) + " is smaller than an element (" +
                    std::to_string(elementSize) + " bytes)");
  if (count > 0) {
    // Overflow-safe form of byteOffset + stride * (count - 1) + elementSize <= byteLength.
    const std::size_t length = view.byteLength;
    const bool fits = byteOffset <= length && elementSize <= length - byteOffset &&
                      (count - 1) <= (length - byteOffset - elementSize) / stride;
    if (!fits)
      fail(where, owner + " (offset " + std::to_string(byteOffset) + ", " + std::to_string(count) + " elements of " +
                      std::to_string(elementSize) + " bytes, stride " + std::to_string(stride) +
                      ") runs past the end of " + viewName + " (" + std::to_string(length) + " bytes)");
  }
  return {buffer.data.data() + view.byteOffset + byteOffset, stride};
}

std::vector<float> AccessorReader::readFloats(int accessorIndex, const std::vector<int>& types,
                                              const std::vector<int>& componentTypes, bool requireNormalizedInts,
                                              const std::string& where) const {
  const tinygltf::Accessor& accessor = accessorAt(accessorIndex, where);
  const std::string name = indexed("accessors", accessorIndex);
  if (std::find(types.begin(), types.end(), accessor.type) == types.end()) {
    std::string allowed;
    for (int t : types) allowed += (allowed.empty() ? "" : " or ") + typeName(t);
    fail(where, name + " has type " + typeName(accessor.type) + "; expected " + allowed);
  }
  if (std::find(componentTypes.begin(), componentTypes.end(), accessor.componentType) == componentTypes.end()) {
    std::string allowed;
    for (int t : componentTypes) allowed += (allowed.empty() ? "" : " or ") + componentTypeName(t);
    fail(where, name + " has componentType " + componentTypeName(accessor.componentType) + " (" +
                    std::to_string(accessor.componentType) + "); expected " + allowed);
  }
  if (requireNormalizedInts && accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !accessor.normalized)
    fail(where, name + " has integer components but is not normalized");

  const std::size_t components = static_cast<std::size_t>(tinygltf::GetNumComponentsInType(accessor.type));
  const std::size_t componentSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
  const std::size_t count = accessor.count;
  std::vector<float> out;
  if (accessor.bufferView < 0) {
    // No bufferView: all zeros (then maybe sparse).
    out.assign(count * components, 0.0f);
  } else {
    const ElementSpan span =
        checkedSpan(accessor.bufferView, accessor.byteOffset, count, components * componentSize, true, name, where);
    out.resize(count * components);
    const std::size_t elementSize = components * componentSize;
    if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT && span.stride == elementSize) {
      if (count > 0) std::memcpy(out.data(), span.data, count * elementSize);  // the file's layout is ours
    } else if (accessor.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT) {
      for (std::size_t i = 0; i < count; ++i)
        std::memcpy(&out[i * components], span.data + i * span.stride, elementSize);
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        const unsigned char* element = span.data + i * span.stride;
        for (std::size_t c = 0; c < components; ++c)
          out[i * components + c] =
              componentToFloat(element + c * componentSize, accessor.componentType, accessor.normalized);
      }
    }
  }
  if (accessor.sparse.isSparse) applySparse(accessor, accessorIndex, components, out, where);
  return out;
}

void AccessorReader::applySparse(const tinygltf::Accessor& accessor, int accessorIndex, std::size_t components,
                                 std::vector<float>& out, const std::string& where) const {
  const std::string name = indexed("accessors", accessorIndex) + ".sparse";
  const auto& sparse = accessor.sparse;
  if (sparse.count < 0 || static_cast<std::size_t>(sparse.count) > accessor.count)
    fail(where, name + ".count " + std::to_string(sparse.count) + " is out of range");
  const auto count = static_cast<std::size_t>(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(where, name + ".indices has componentType " + componentTypeName(indexType));
  const std::size_t indexSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(indexType)));
  const std::size_t componentSize =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType)));
  const ElementSpan indices =
      checkedSpan(sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset), count, indexSize,
                  false, name + ".indices", where);
  const ElementSpan values = checkedSpan(sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset),
                                         count, components * componentSize, false, name + ".values", where);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint32_t target = componentToIndex(indices.data + i * indices.stride, indexType);
    if (target >= accessor.count)
      fail(where, name + ".indices: index " + std::to_string(target) + " is out of range (count " +
                      std::to_string(accessor.count) + ")");
    for (std::size_t c = 0; c < components; ++c)
      out[target * components + c] = componentToFloat(values.data + i * values.stride + c * componentSize,
                                                      accessor.componentType, accessor.normalized);
  }
}

std::vector<std::uint32_t> AccessorReader::readIndices(int accessorIndex, const std::string& where) const {
  const tinygltf::Accessor& accessor = accessorAt(accessorIndex, where);
  const std::string name = indexed("accessors", accessorIndex);
  if (accessor.type != TINYGLTF_TYPE_SCALAR)
    fail(where, name + " has type " + typeName(accessor.type) + "; indices must be SCALAR");
  const int type = accessor.componentType;
  if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(where, name + " has componentType " + componentTypeName(type) +
                    "; indices must be UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  if (accessor.sparse.isSparse) fail(where, name + ": index accessors cannot be sparse");
  if (accessor.bufferView < 0) return std::vector<std::uint32_t>(accessor.count, 0);  // zeros (glTF 3.6.2.3)
  const std::size_t size =
      static_cast<std::size_t>(tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(type)));
  const ElementSpan span =
      checkedSpan(accessor.bufferView, accessor.byteOffset, accessor.count, size, false, name, where);
  std::vector<std::uint32_t> out(accessor.count);
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    if (!out.empty()) std::memcpy(out.data(), span.data, out.size() * sizeof(std::uint32_t));
  } else if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      std::uint16_t v;
      std::memcpy(&v, span.data + 2 * i, 2);
      out[i] = v;
    }
  } else {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = span.data[i];
  }
  return out;
}

}  // namespace quatview
