// KHR_draco_mesh_compression: primitives decoded by Draco into plain accessors.
#include <draco/compression/decode.h>
#include <draco/mesh/mesh.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <utility>

#include "gltf/compressed_data.h"
#include "gltf/gltf_checks.h"

namespace quatview {
namespace {

using json = nlohmann::json;
constexpr const char* kName = "KHR_draco_mesh_compression";

// What one accessor asks of the decoded data (glTF 3.6.2).
struct Layout {
  std::size_t count = 0, components = 0, componentSize = 0, stride = 0;
  int componentType = 0;
  bool normalized = false;
};

// The layout accessors[index] describes, or "" in `problem` why it cannot hold decoded data.
std::optional<Layout> layoutOf(const json& root, const json& index, bool isIndices, std::string& problem) {
  const json* accessors = root.contains("accessors") ? &root["accessors"] : nullptr;
  if (!index.is_number_unsigned() || !accessors || !accessors->is_array() ||
      index.get<std::uint64_t>() >= accessors->size()) {
    problem = "refers to accessor " + index.dump() + ", which does not exist";
    return std::nullopt;
  }
  const json& accessor = (*accessors)[index.get<std::size_t>()];
  const std::string name = "accessors[" + index.dump() + "]";
  Layout layout;
  const auto count = accessor.find("count");
  const auto componentType = accessor.find("componentType");
  const auto type = accessor.find("type");
  if (count == accessor.end() || !count->is_number_unsigned() || componentType == accessor.end() ||
      !componentType->is_number_integer() || type == accessor.end() || !type->is_string()) {
    problem = name + " needs a count, componentType and type";
    return std::nullopt;
  }
  layout.count = count->get<std::size_t>();
  layout.componentType = componentType->get<int>();
  // Matrices are never vertex attributes or indices.
  layout.components = type->get<std::string>().rfind("MAT", 0) == 0 ? 0 : componentCount(type->get<std::string>());
  layout.componentSize = componentSize(layout.componentType);
  layout.normalized = accessor.value("normalized", false);
  if (layout.components == 0 || layout.componentSize == 0 || (isIndices && layout.components != 1)) {
    problem = name + " has a type or componentType Draco data cannot be written as";
    return std::nullopt;
  }
  const std::size_t element = layout.components * layout.componentSize;
  // Vertex attributes start every element on 4 bytes (glTF 3.6.2.4); indices are tightly packed.
  layout.stride = isIndices ? element : (element + 3) / 4 * 4;
  return layout;
}

// One decoded value as the accessor's component type: floats as they are, integers by value, and
// floats into normalized integers rounded to the nearest step (glTF 3.11).
template <typename T>
bool toComponent(float value, bool normalized, T& out) {
  if constexpr (std::is_floating_point_v<T>) {
    out = value;
    return std::isfinite(value);
  } else {
    if (!std::isfinite(value)) return false;
    const double scaled = normalized ? double(value) * double(std::numeric_limits<T>::max()) : double(value);
    const double rounded = std::round(scaled);
    if (rounded < double(std::numeric_limits<T>::min()) || rounded > double(std::numeric_limits<T>::max()))
      return false;
    out = static_cast<T>(rounded);
    return true;
  }
}

// Writes every point's value of `attribute` as T into out (layout.stride apart); "" or why not.
template <typename T>
std::string writeValues(const draco::PointCloud& cloud, const draco::PointAttribute& attribute, const Layout& layout,
                        unsigned char* out) {
  const bool integerToInteger =
      std::is_integral_v<T> && attribute.data_type() != draco::DT_FLOAT32 && attribute.data_type() != draco::DT_FLOAT64;
  T values[4] = {};
  float floats[4] = {};
  for (draco::PointIndex p(0); p < cloud.num_points(); ++p) {
    const draco::AttributeValueIndex v = attribute.mapped_index(p);
    if (v.value() >= attribute.size()) return "point " + std::to_string(p.value()) + " has no value";
    const auto n = static_cast<int8_t>(layout.components);
    bool ok = true;
    if (integerToInteger) {
      ok = attribute.ConvertValue<T>(v, n, values);  // by value, range-checked by Draco
    } else {
      ok = attribute.ConvertValue<float>(v, n, floats);
      for (std::size_t c = 0; ok && c < layout.components; ++c)
        ok = toComponent(floats[c], layout.normalized, values[c]);
    }
    if (!ok) return "value " + std::to_string(p.value()) + " does not fit the accessor's componentType";
    std::memcpy(out + std::size_t{p.value()} * layout.stride, values, layout.components * sizeof(T));
  }
  return "";
}

std::string writeAttribute(const draco::PointCloud& cloud, const draco::PointAttribute& attribute, const Layout& layout,
                           unsigned char* out) {
  switch (layout.componentType) {
    case componentNumber(ComponentType::Byte): return writeValues<std::int8_t>(cloud, attribute, layout, out);
    case componentNumber(ComponentType::UnsignedByte): return writeValues<std::uint8_t>(cloud, attribute, layout, out);
    case componentNumber(ComponentType::Short): return writeValues<std::int16_t>(cloud, attribute, layout, out);
    case componentNumber(ComponentType::UnsignedShort):
      return writeValues<std::uint16_t>(cloud, attribute, layout, out);
    case componentNumber(ComponentType::UnsignedInt): return writeValues<std::uint32_t>(cloud, attribute, layout, out);
    default: return writeValues<float>(cloud, attribute, layout, out);
  }
}

std::string writeIndices(const draco::Mesh& mesh, const Layout& layout, unsigned char* out) {
  const std::uint64_t largest = layout.componentSize == 1 ? 0xFFu : layout.componentSize == 2 ? 0xFFFFu : 0xFFFFFFFFu;
  std::size_t at = 0;
  for (draco::FaceIndex f(0); f < mesh.num_faces(); ++f)
    for (const draco::PointIndex& p : mesh.face(f)) {
      const std::uint32_t value = p.value();
      if (value >= mesh.num_points() || value > largest)
        return "index " + std::to_string(value) + " is out of range for the accessor";
      std::memcpy(out + at, &value, layout.componentSize);  // little-endian: the low bytes
      at += layout.componentSize;
    }
  return "";
}

// The accessors of one primitive that the Draco stream fills, with where each is written.
struct Target {
  std::size_t accessor = 0;
  Layout layout;
  std::uint32_t uniqueId = 0;  // the Draco attribute; unused for the indices
  std::size_t offset = 0;      // in the new buffer
};

class PrimitiveDecoder {
 public:
  PrimitiveDecoder(json& root, BufferBytes& buffers, const LoadLimits& limits, DecodeBudget& budget)
      : root_(root), buffers_(buffers), limits_(limits), budget_(budget) {}

  // "" or why the primitive's Draco data cannot be decoded.
  std::string decode(const json& primitive, const json& extension);

 private:
  std::string plan(const json& primitive, const json& extension);
  std::string compressedBytes(const json& extension, const unsigned char*& data, std::size_t& size) const;
  void writeDocument();

  json& root_;
  BufferBytes& buffers_;
  const LoadLimits& limits_;
  DecodeBudget& budget_;
  std::vector<Target> attributes_;
  std::optional<Target> indices_;
  std::size_t bytes_ = 0;
  Bytes out_;
};

std::string PrimitiveDecoder::plan(const json& primitive, const json& extension) {
  const auto map = extension.find("attributes");
  const auto plainAttributes = primitive.find("attributes");
  if (map == extension.end() || !map->is_object()) return "attributes must be an object";
  if (plainAttributes == primitive.end() || !plainAttributes->is_object())
    return "the primitive has no attributes object";
  std::string problem;
  for (auto it = map->begin(); it != map->end(); ++it) {
    if (!it->is_number_unsigned() || it->get<std::uint64_t>() > std::numeric_limits<std::uint32_t>::max())
      return "attributes." + it.key() + " is not a Draco attribute id";
    const auto plain = plainAttributes->find(it.key());
    if (plain == plainAttributes->end()) return "attributes." + it.key() + " is not an attribute of the primitive";
    const auto layout = layoutOf(root_, *plain, false, problem);
    if (!layout) return "attributes." + it.key() + " " + problem;
    if (layout->count > limits_.vertices)
      return "attributes." + it.key() + " has " + std::to_string(layout->count) +
             " vertices, more than --limit vertices=" + std::to_string(limits_.vertices);
    attributes_.push_back({plain->get<std::size_t>(), *layout, it->get<std::uint32_t>(), bytes_});
    bytes_ += layout->count * layout->stride;
  }
  if (const auto indices = primitive.find("indices"); indices != primitive.end()) {
    const auto layout = layoutOf(root_, *indices, true, problem);
    if (!layout) return "the indices " + problem;
    if (layout->count > limits_.indices)
      return "the indices have " + std::to_string(layout->count) +
             " elements, more than --limit indices=" + std::to_string(limits_.indices);
    bytes_ = (bytes_ + 3) / 4 * 4;
    indices_ = Target{indices->get<std::size_t>(), *layout, 0, bytes_};
    bytes_ += layout->count * layout->stride;
  }
  return "";
}

std::string PrimitiveDecoder::compressedBytes(const json& extension, const unsigned char*& data,
                                              std::size_t& size) const {
  const auto viewIndex = extension.find("bufferView");
  const json* views = root_.contains("bufferViews") ? &root_["bufferViews"] : nullptr;
  if (viewIndex == extension.end() || !viewIndex->is_number_unsigned() || !views || !views->is_array() ||
      viewIndex->get<std::uint64_t>() >= views->size())
    return "bufferView must name one of the file's bufferViews";
  const json& view = (*views)[viewIndex->get<std::size_t>()];
  const std::uint64_t buffer = view.value("buffer", std::uint64_t{~0u}), offset = view.value("byteOffset", 0u),
                      length = view.value("byteLength", 0u);
  if (buffer >= buffers_.size() || !buffers_[buffer]) return "its bufferView's buffer has no data";
  const Bytes& bytes = *buffers_[buffer];
  if (offset > bytes.size() || length > bytes.size() - offset)
    return "its bufferView (bytes " + std::to_string(offset) + " + " + std::to_string(length) +
           ") runs past the end of its buffer (" + std::to_string(bytes.size()) + " bytes)";
  data = bytes.data() + offset;
  size = static_cast<std::size_t>(length);
  return "";
}

std::string PrimitiveDecoder::decode(const json& primitive, const json& extension) {
  if (std::string problem = plan(primitive, extension); !problem.empty()) return problem;
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  if (std::string problem = compressedBytes(extension, data, size); !problem.empty()) return problem;

  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto decoded = decoder.DecodePointCloudFromBuffer(&in);
  if (!decoded.ok()) return "the Draco data is corrupt: " + decoded.status().error_msg_string();
  const std::unique_ptr<draco::PointCloud> cloud = std::move(decoded).value();
  const auto* mesh = dynamic_cast<const draco::Mesh*>(cloud.get());

  // The decoded sizes against what the accessors say, before anything is allocated.
  for (const Target& t : attributes_) {
    const draco::PointAttribute* attribute = cloud->GetAttributeByUniqueId(t.uniqueId);
    if (!attribute) return "the Draco data has no attribute with id " + std::to_string(t.uniqueId);
    if (cloud->num_points() != t.layout.count)
      return "the Draco data has " + std::to_string(cloud->num_points()) + " points but accessors[" +
             std::to_string(t.accessor) + "] has count " + std::to_string(t.layout.count);
    if (static_cast<std::size_t>(attribute->num_components()) != t.layout.components)
      return "Draco attribute " + std::to_string(t.uniqueId) + " has " + std::to_string(attribute->num_components()) +
             " components but accessors[" + std::to_string(t.accessor) + "] has " + std::to_string(t.layout.components);
  }
  if (indices_) {
    const std::uint64_t faces = mesh ? mesh->num_faces() : 0;
    if (faces * 3 != indices_->layout.count)
      return "the Draco data has " + std::to_string(faces) + " triangles but the indices accessor has count " +
             std::to_string(indices_->layout.count);
  }
  if (!budget_.charge(bytes_))
    return "decoding it needs " + std::to_string(bytes_) + " bytes, more than is left of --limit file-bytes";

  out_.assign(bytes_, 0);
  for (const Target& t : attributes_)
    if (std::string problem =
            writeAttribute(*cloud, *cloud->GetAttributeByUniqueId(t.uniqueId), t.layout, out_.data() + t.offset);
        !problem.empty())
      return "Draco attribute " + std::to_string(t.uniqueId) + ": " + problem;
  if (indices_ && mesh)
    if (std::string problem = writeIndices(*mesh, indices_->layout, out_.data() + indices_->offset); !problem.empty())
      return problem;
  writeDocument();
  return "";
}

// The decoded bytes become a new buffer, one bufferView per accessor.
void PrimitiveDecoder::writeDocument() {
  json& buffers = root_["buffers"];
  json& views = root_["bufferViews"];
  const std::size_t buffer = buffers.size();
  buffers.push_back({{"byteLength", out_.size()}});
  buffers_.resize(buffer);
  buffers_.push_back(std::move(out_));
  auto point = [&](const Target& t) {
    json view = {{"buffer", buffer}, {"byteOffset", t.offset}, {"byteLength", t.layout.count * t.layout.stride}};
    if (t.layout.stride != t.layout.components * t.layout.componentSize) view["byteStride"] = t.layout.stride;
    views.push_back(view);
    json& accessor = root_["accessors"][t.accessor];
    accessor["bufferView"] = views.size() - 1;
    accessor["byteOffset"] = 0;
  };
  for (const Target& t : attributes_) point(t);
  if (indices_) point(*indices_);
}

// The accessors a primitive's Draco stream fills: those of the attributes it maps, and the indices.
std::vector<std::size_t> decodedAccessors(const json& primitive, const json& extension) {
  std::vector<std::size_t> out;
  const auto map = extension.find("attributes");
  const auto attributes = primitive.find("attributes");
  if (map != extension.end() && map->is_object() && attributes != primitive.end() && attributes->is_object())
    for (auto it = map->begin(); it != map->end(); ++it)
      if (const auto plain = attributes->find(it.key()); plain != attributes->end() && plain->is_number_unsigned())
        out.push_back(plain->get<std::size_t>());
  if (const auto indices = primitive.find("indices"); indices != primitive.end() && indices->is_number_unsigned())
    out.push_back(indices->get<std::size_t>());
  return out;
}

}  // namespace

void decodeDracoPrimitives(json& root, BufferBytes& buffers, const LoadLimits& limits, DecodeBudget& budget,
                           std::vector<Issue>& issues) {
  const auto meshes = root.find("meshes");
  if (meshes == root.end() || !meshes->is_array()) return;
  if (const auto list = root.find("buffers"); list != root.end() && list->is_array() && buffers.size() < list->size())
    buffers.resize(list->size());
  std::map<std::size_t, std::string> decodedBy;  // accessor -> the primitive that wrote it
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    const json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
      const json& primitive = mesh["primitives"][p];
      if (!primitive.is_object() || !primitive.contains("extensions") || !primitive["extensions"].is_object()) continue;
      const auto extension = primitive["extensions"].find(kName);
      if (extension == primitive["extensions"].end()) continue;
      const std::string pointer =
          "/meshes/" + std::to_string(m) + "/primitives/" + std::to_string(p) + "/extensions/" + kName;
      std::string problem = extension->is_object() ? "" : "is not an object";
      // An accessor written by another primitive's stream would be overwritten by this one's.
      for (const std::size_t a : decodedAccessors(primitive, *extension))
        if (const auto [at, inserted] = decodedBy.emplace(a, pointer); !inserted && problem.empty())
          problem = "accessors[" + std::to_string(a) + "] is also decoded by " + dottedPointer(at->second);
      if (problem.empty()) problem = PrimitiveDecoder(root, buffers, limits, budget).decode(primitive, *extension);
      if (!problem.empty()) issues.push_back({Severity::Error, "QUATVIEW_DRACO_DECODE", pointer, problem, true});
    }
  }
}

}  // namespace quatview
