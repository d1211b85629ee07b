// EXT_meshopt_compression: bufferViews decoded by meshoptimizer's codecs into their plain ranges.
#include <meshoptimizer.h>

#include <cstring>
#include <string>

#include "gltf/compressed_data.h"

namespace quatview {
namespace {

using json = nlohmann::json;
constexpr const char* kName = "EXT_meshopt_compression";

// The unsigned integer `object[key]`, or `fallback` when absent; nullopt when present but not one.
std::optional<std::uint64_t> unsignedMember(const json& object, const char* key,
                                            std::optional<std::uint64_t> fallback) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  if (!it->is_number_unsigned()) return std::nullopt;
  return it->get<std::uint64_t>();
}

std::string stringMember(const json& object, const char* key, const std::string& fallback) {
  const auto it = object.find(key);
  return it != object.end() && it->is_string() ? it->get<std::string>() : fallback;
}

// Decodes one bufferView's extension; returns "" or why it cannot be decoded.
std::string decodeView(const json& view, const json& extension, const json& bufferList, BufferBytes& buffers,
                       DecodeBudget& budget) {
  const auto source = unsignedMember(extension, "buffer", std::nullopt);
  const auto sourceOffset = unsignedMember(extension, "byteOffset", 0);
  const auto sourceLength = unsignedMember(extension, "byteLength", std::nullopt);
  const auto stride = unsignedMember(extension, "byteStride", std::nullopt);
  const auto count = unsignedMember(extension, "count", std::nullopt);
  const auto target = unsignedMember(view, "buffer", std::nullopt);
  const auto targetOffset = unsignedMember(view, "byteOffset", 0);
  const auto targetLength = unsignedMember(view, "byteLength", std::nullopt);
  if (!source || !sourceOffset || !sourceLength || !stride || !count)
    return "buffer, byteLength, byteStride and count must be unsigned integers";
  if (!target || !targetOffset || !targetLength) return "the bufferView's buffer, byteOffset or byteLength is invalid";
  if (*source >= buffers.size() || !buffers[*source])
    return "its source buffer " + std::to_string(*source) + " has no data";
  if (*target >= bufferList.size() || *target >= buffers.size() || !bufferList[*target].is_object())
    return "the bufferView's buffer " + std::to_string(*target) + " does not exist";
  const std::string mode = stringMember(extension, "mode", "");
  const std::string filter = stringMember(extension, "filter", "NONE");

  const Bytes& in = *buffers[*source];
  if (*sourceOffset > in.size() || *sourceLength > in.size() - *sourceOffset)
    return "its source range (bytes " + std::to_string(*sourceOffset) + " + " + std::to_string(*sourceLength) +
           ") runs past the end of buffers[" + std::to_string(*source) + "] (" + std::to_string(in.size()) + " bytes)";
  if (*stride == 0 || *stride > 256 || *count > (std::uint64_t{1} << 32))
    return "byteStride " + std::to_string(*stride) + " or count " + std::to_string(*count) + " is out of range";
  const std::uint64_t decoded = *count * *stride;
  if (decoded > *targetLength)
    return std::to_string(*count) + " elements of " + std::to_string(*stride) +
           " bytes do not fit in the bufferView (" + std::to_string(*targetLength) + " bytes)";

  // The target: a fallback buffer without data becomes zeros of its byteLength (budgeted).
  std::optional<Bytes>& out = buffers[*target];
  if (!out) {
    const auto length = unsignedMember(bufferList[*target], "byteLength", std::nullopt);
    if (!length) return "buffers[" + std::to_string(*target) + "] has no valid byteLength";
    if (!budget.charge(*length))
      return "decoding needs buffers[" + std::to_string(*target) + "] (" + std::to_string(*length) +
             " bytes), more than is left of --limit file-bytes";
    out.emplace(static_cast<std::size_t>(*length), 0);
  }
  if (*targetOffset > out->size() || decoded > out->size() - *targetOffset)
    return "the bufferView (bytes " + std::to_string(*targetOffset) + " + " + std::to_string(decoded) +
           ") runs past the end of buffers[" + std::to_string(*target) + "]";
  if (*source == *target && *sourceOffset < *targetOffset + decoded && *targetOffset < *sourceOffset + *sourceLength)
    return "its source range overlaps the range it decodes into";

  unsigned char* destination = out->data() + *targetOffset;
  const unsigned char* data = in.data() + *sourceOffset;
  const auto n = static_cast<std::size_t>(*count), size = static_cast<std::size_t>(*stride),
             length = static_cast<std::size_t>(*sourceLength);
  int result = -1;
  if (mode == "ATTRIBUTES") {
    if (size % 4 != 0) return "ATTRIBUTES need a byteStride divisible by 4, not " + std::to_string(size);
    result = meshopt_decodeVertexBuffer(destination, n, size, data, length);
  } else if (mode == "TRIANGLES" || mode == "INDICES") {
    if (size != 2 && size != 4) return mode + " need a byteStride of 2 or 4, not " + std::to_string(size);
    if (mode == "TRIANGLES" && n % 3 != 0) return "TRIANGLES need a count divisible by 3";
    result = mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(destination, n, size, data, length)
                                 : meshopt_decodeIndexSequence(destination, n, size, data, length);
  } else {
    return "mode \"" + mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES";
  }
  if (result != 0) return "the " + mode + " data is corrupt (meshoptimizer error " + std::to_string(result) + ")";

  if (filter != "NONE" && mode != "ATTRIBUTES") return "filter " + filter + " applies to ATTRIBUTES only";
  if (filter == "OCTAHEDRAL") {
    if (size != 4 && size != 8) return "OCTAHEDRAL needs a byteStride of 4 or 8";
    meshopt_decodeFilterOct(destination, n, size);
  } else if (filter == "QUATERNION") {
    if (size != 8) return "QUATERNION needs a byteStride of 8";
    meshopt_decodeFilterQuat(destination, n, size);
  } else if (filter == "EXPONENTIAL") {
    meshopt_decodeFilterExp(destination, n, size);
  } else if (filter != "NONE") {
    return "filter \"" + filter + "\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL";
  }
  return "";
}

}  // namespace

void decodeMeshoptViews(json& root, BufferBytes& buffers, DecodeBudget& budget, std::vector<Issue>& issues) {
  const auto views = root.find("bufferViews");
  const auto bufferList = root.find("buffers");
  if (views == root.end() || !views->is_array() || bufferList == root.end() || !bufferList->is_array()) return;
  if (buffers.size() < bufferList->size()) buffers.resize(bufferList->size());
  for (std::size_t i = 0; i < views->size(); ++i) {
    const json& view = (*views)[i];
    if (!view.is_object() || !view.contains("extensions") || !view["extensions"].is_object()) continue;
    const auto extension = view["extensions"].find(kName);
    if (extension == view["extensions"].end()) continue;
    const std::string pointer = "/bufferViews/" + std::to_string(i) + "/extensions/" + kName;
    const std::string problem =
        extension->is_object() ? decodeView(view, *extension, *bufferList, buffers, budget) : "is not an object";
    if (!problem.empty()) issues.push_back({Severity::Error, "QUATVIEW_MESHOPT_DECODE", pointer, problem, true});
  }
}

}  // namespace quatview
