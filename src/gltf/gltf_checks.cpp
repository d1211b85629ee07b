#include "gltf/gltf_checks.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include <glm/glm.hpp>

#include "core/number_text.h"
#include "gltf/gltf_attribute_formats.h"
#include "scene/animation_pointer.h"

namespace quatview {

bool isInteger(const nlohmann::json& v) {
  if (v.is_number_integer()) return true;
  if (!v.is_number_float()) return false;
  const double d = v.get<double>();
  return std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9007199254740992.0;
}

std::int64_t asInt64(const nlohmann::json& v) {
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    return u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
               ? std::numeric_limits<std::int64_t>::max()
               : static_cast<std::int64_t>(u);
  }
  if (v.is_number_integer()) return v.get<std::int64_t>();
  return static_cast<std::int64_t>(v.get<double>());
}

namespace {

using json = nlohmann::json;

constexpr double kInfinity = std::numeric_limits<double>::infinity();  // for number ranges (doubles)

// glTF's componentType numbers by name, as the JSON has them.
constexpr std::int64_t kByte = componentNumber(ComponentType::Byte);
constexpr std::int64_t kUnsignedByte = componentNumber(ComponentType::UnsignedByte);
constexpr std::int64_t kShort = componentNumber(ComponentType::Short);
constexpr std::int64_t kUnsignedShort = componentNumber(ComponentType::UnsignedShort);
constexpr std::int64_t kUnsignedInt = componentNumber(ComponentType::UnsignedInt);
constexpr std::int64_t kFloat = componentNumber(ComponentType::Float);

// An index path builder: "/meshes/0" + "primitives" -> "/meshes/0/primitives".
std::string at(const std::string& pointer, const std::string& key) {
  std::string escaped;
  for (char c : key) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
  return pointer + "/" + escaped;
}
std::string at(const std::string& pointer, std::size_t index) { return pointer + "/" + std::to_string(index); }

// A JSON value as the file wrote it, short.
std::string shown(const json& value) { return shortened(value.dump(), 60); }

const char* kindName(json::value_t t) {
  switch (t) {
    case json::value_t::object: return "object";
    case json::value_t::array: return "array";
    case json::value_t::string: return "string";
    case json::value_t::boolean: return "boolean";
    case json::value_t::null: return "null";
    default: return "number";
  }
}

class Checker {
 public:
  Checker(const json& root, std::vector<Issue>& issues) : root_(root), issues_(issues) {}

  void add(Severity severity, bool refuses, const std::string& code, const std::string& pointer,
           const std::string& message) {
    issues_.push_back({severity, code, pointer, message, refuses});
  }
  // A validator error that changes what would be drawn: render and view refuse the file.
  void refuse(const std::string& code, const std::string& pointer, const std::string& message) {
    add(Severity::Error, true, code, pointer, message);
  }
  // A validator error quatview can draw through (e.g. a wrong min/max): reported, not refused.
  void tolerate(const std::string& code, const std::string& pointer, const std::string& message) {
    add(Severity::Error, false, code, pointer, message);
  }
  void warn(const std::string& code, const std::string& pointer, const std::string& message) {
    add(Severity::Warning, false, code, pointer, message);
  }
  // What the checks decided, for the builder.
  CheckedFacts& facts() { return facts_; }

  // The member `key` of `object` if present and of `kind`; a wrong type is TYPE_MISMATCH.
  const json* member(const json& object, const std::string& pointer, const char* key, json::value_t kind,
                     bool required = false) {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) refuse("UNDEFINED_PROPERTY", pointer, std::string("property \"") + key + "\" must be defined");
      return nullptr;
    }
    const bool numberWanted = kind == json::value_t::number_float;
    const bool ok = numberWanted ? it->is_number() : it->type() == kind;
    if (!ok) {
      refuse("TYPE_MISMATCH", at(pointer, key), shown(*it) + " is not " + article(kind));
      return nullptr;
    }
    return &*it;
  }
  const json* object(const json& o, const std::string& p, const char* key, bool required = false) {
    return member(o, p, key, json::value_t::object, required);
  }
  const json* array(const json& o, const std::string& p, const char* key, bool required = false) {
    return member(o, p, key, json::value_t::array, required);
  }
  const json* string(const json& o, const std::string& p, const char* key, bool required = false) {
    return member(o, p, key, json::value_t::string, required);
  }
  const json* boolean(const json& o, const std::string& p, const char* key) {
    return member(o, p, key, json::value_t::boolean);
  }
  std::optional<double> number(const json& o, const std::string& p, const char* key, double low = -kInfinity,
                               double high = kInfinity, bool required = false) {
    const json* v = member(o, p, key, json::value_t::number_float, required);
    if (!v) return std::nullopt;
    const double d = v->get<double>();
    if (!(d >= low && d <= high)) {
      refuse("VALUE_NOT_IN_RANGE", at(p, key), "value " + shown(*v) + " is out of range");
      return std::nullopt;
    }
    return d;
  }
  // A whole number in [low, high].
  std::optional<std::int64_t> integer(const json& o, const std::string& p, const char* key, std::int64_t low,
                                      std::int64_t high = std::numeric_limits<std::int64_t>::max(),
                                      bool required = false) {
    const json* v = member(o, p, key, json::value_t::number_float, required);
    if (!v) return std::nullopt;
    if (!isInteger(*v)) {
      refuse("TYPE_MISMATCH", at(p, key), shown(*v) + " is not an integer");
      return std::nullopt;
    }
    const std::int64_t i = asInt64(*v);
    if (i < low || i > high || (v->is_number_unsigned() && i == std::numeric_limits<std::int64_t>::max())) {
      refuse("VALUE_NOT_IN_RANGE", at(p, key), "value " + shown(*v) + " is out of range");
      return std::nullopt;
    }
    return i;
  }
  // An index into the top-level array `target`: TYPE_MISMATCH when not an integer, INVALID_INDEX when
  // negative, UNRESOLVED_REFERENCE when past its end.
  std::optional<std::size_t> indexValue(const json& v, const std::string& pointer, const char* target) {
    if (!isInteger(v)) {
      refuse("TYPE_MISMATCH", pointer, shown(v) + " is not an integer index");
      return std::nullopt;
    }
    if (asInt64(v) < 0) {
      refuse("INVALID_INDEX", pointer, shown(v) + " is not a valid index (a non-negative integer)");
      return std::nullopt;
    }
    const auto i = static_cast<std::uint64_t>(asInt64(v));
    if (i >= size(target)) {  // a huge index saturates in asInt64, so it lands here too
      refuse("UNRESOLVED_REFERENCE", pointer,
             "refers to " + std::string(target) + "[" + shown(v) + "], but the file has " +
                 std::to_string(size(target)) + " " + target);
      return std::nullopt;
    }
    return static_cast<std::size_t>(i);
  }
  std::optional<std::size_t> index(const json& o, const std::string& p, const char* key, const char* target,
                                   bool required = false) {
    const auto it = o.find(key);
    if (it == o.end()) {
      if (required) refuse("UNDEFINED_PROPERTY", p, std::string("property \"") + key + "\" must be defined");
      return std::nullopt;
    }
    return indexValue(*it, at(p, key), target);
  }
  // A fixed-length array of numbers.
  const json* numbers(const json& o, const std::string& p, const char* key, std::size_t length) {
    const json* a = array(o, p, key);
    if (!a) return nullptr;
    if (a->size() != length) {
      refuse("ARRAY_LENGTH_NOT_IN_LIST", at(p, key),
             "has " + std::to_string(a->size()) + " elements; " + std::to_string(length) + " expected");
      return nullptr;
    }
    for (std::size_t i = 0; i < a->size(); ++i)
      if (!(*a)[i].is_number()) {
        // The validator points at the array of numbers (at the element of an array of strings).
        refuse("ARRAY_TYPE_MISMATCH", at(p, key),
               "element " + std::to_string(i) + " (" + shown((*a)[i]) + ") is not a number");
        return nullptr;
      }
    return a;
  }
  // Top-level array `name`: each element must be an object; `each` checks one.
  void forEach(const char* name, const std::function<void(const json&, const std::string&, std::size_t)>& each) {
    const auto it = root_.find(name);
    if (it == root_.end() || !it->is_array()) return;
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string p = at(at("", name), i);
      if (!(*it)[i].is_object()) {
        refuse("TYPE_MISMATCH", p, shown((*it)[i]) + " is not an object");
        continue;
      }
      each((*it)[i], p, i);
    }
  }
  std::size_t size(const char* name) const {
    const auto it = root_.find(name);
    return it != root_.end() && it->is_array() ? it->size() : 0;
  }
  const json* element(const char* name, std::size_t i) const {
    const auto it = root_.find(name);
    if (it == root_.end() || !it->is_array() || i >= it->size() || !(*it)[i].is_object()) return nullptr;
    return &(*it)[i];
  }
  const json& root() const { return root_; }

 private:
  static std::string article(json::value_t kind) {
    const std::string name = kindName(kind);
    return (name[0] == 'a' || name[0] == 'o' ? "an " : "a ") + name;
  }
  const json& root_;
  std::vector<Issue>& issues_;
  CheckedFacts facts_;
};

void checkAsset(Checker& c, bool& supported) {
  const json& root = c.root();
  const json* asset = c.object(root, "", "asset", true);
  supported = asset != nullptr;
  if (!asset) return;
  const json* version = c.string(*asset, "/asset", "version", true);
  if (!version) {
    supported = false;
    return;
  }
  const auto parse = [](const std::string& text, int& major, int& minor) {
    char* end = nullptr;
    const long ma = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '.') return false;
    const char* minorStart = end + 1;
    const long mi = std::strtol(minorStart, &end, 10);
    if (end == minorStart || *end != '\0' || ma < 0 || mi < 0 || ma > 1000 || mi > 1000) return false;
    major = static_cast<int>(ma);
    minor = static_cast<int>(mi);
    return true;
  };
  int major = 0, minor = 0;
  const std::string text = version->get<std::string>();
  if (!parse(text, major, minor)) {
    c.refuse("PATTERN_MISMATCH", "/asset/version", shown(*version) + " is not a version MAJOR.MINOR");
    supported = false;
    return;
  }
  if (major == 1) {
    c.refuse("UNKNOWN_ASSET_MAJOR_VERSION", "/asset/version",
             "this is a glTF 1.0 file (version " + shown(*version) + "); quatview reads glTF 2.0 only");
    supported = false;
  } else if (major != 2) {
    c.refuse("UNKNOWN_ASSET_MAJOR_VERSION", "/asset/version",
             "glTF version " + shown(*version) + " is not 2.x; quatview reads glTF 2.0");
    supported = false;
  } else if (minor > 0) {
    c.warn("UNKNOWN_ASSET_MINOR_VERSION", "/asset/version",
           "glTF version " + shown(*version) + " is newer than 2.0; read as 2.0");
  }
  if (const json* minVersion = c.string(*asset, "/asset", "minVersion")) {
    int minMajor = 0, minMinor = 0;
    if (!parse(minVersion->get<std::string>(), minMajor, minMinor)) {
      c.refuse("PATTERN_MISMATCH", "/asset/minVersion", shown(*minVersion) + " is not a version MAJOR.MINOR");
    } else if (minMajor != 2) {
      c.refuse("UNKNOWN_ASSET_MAJOR_VERSION", "/asset/minVersion",
               "minVersion " + shown(*minVersion) + " is not 2.x; quatview reads glTF 2.0");
    } else if (supported && (minMajor > major || (minMajor == major && minMinor > minor))) {
      c.refuse("ASSET_MIN_VERSION_GREATER_THAN_VERSION", "/asset/minVersion",
               "minVersion " + shown(*minVersion) + " is greater than version " + shown(*version));
    }
  }
}

// Whether the file's extensionsUsed names `extension`.
bool usesExtension(const json& root, const char* extension) {
  const auto used = root.find("extensionsUsed");
  return used != root.end() && used->is_array() &&
         std::find(used->begin(), used->end(), json(extension)) != used->end();
}

// Image formats an extension the file uses allows: WebP (EXT_texture_webp, decoded) and KTX2
// (KHR_texture_basisu, never decoded: its textures are drawn from their fallback).
bool enabledByExtension(const json& root, const std::string& mime) {
  const char* extension = mime == "image/webp" ? "EXT_texture_webp" : mime == "image/ktx2" ? "KHR_texture_basisu" : "";
  return *extension != 0 && usesExtension(root, extension);
}

// glTF 1.0 keeps its top-level collections in objects keyed by id, not arrays.
bool looksLikeGltf1(const json& root) {
  for (const char* name : {"meshes", "nodes", "accessors", "bufferViews", "buffers", "materials", "scenes"}) {
    const auto it = root.find(name);
    if (it != root.end() && it->is_object()) return true;
  }
  return false;
}

// The extension lists' elements (checkDocument reports a list that is not an array).
void checkExtensions(Checker& c) {
  const json& root = c.root();
  const auto list = [&](const char* name) -> const json* {
    const auto it = root.find(name);
    return it != root.end() && it->is_array() ? &*it : nullptr;
  };
  std::set<std::string> used;
  bool quantizationOptional = false;  // KHR_mesh_quantization used (at usedAt) and not required
  std::size_t usedAt = 0;
  if (const json* names = list("extensionsUsed"))
    for (std::size_t i = 0; i < names->size(); ++i) {
      if (!(*names)[i].is_string()) {
        c.refuse("ARRAY_TYPE_MISMATCH", at("/extensionsUsed", i), shown((*names)[i]) + " is not a string");
        continue;
      }
      if (!used.insert((*names)[i].get<std::string>()).second)
        c.tolerate("DUPLICATE_ELEMENTS", at("/extensionsUsed", i), "duplicate element " + shown((*names)[i]));
      else if ((*names)[i] == "KHR_mesh_quantization") {
        quantizationOptional = true;
        usedAt = i;
      }
    }
  if (const json* names = list("extensionsRequired"))
    for (std::size_t i = 0; i < names->size(); ++i) {
      const std::string p = at("/extensionsRequired", i);
      if (!(*names)[i].is_string()) {
        c.refuse("ARRAY_TYPE_MISMATCH", p, shown((*names)[i]) + " is not a string");
        continue;
      }
      const std::string name = (*names)[i].get<std::string>();
      if (name == "KHR_mesh_quantization") quantizationOptional = false;  // required, as it must be
      if (!used.count(name))
        c.refuse("UNUSED_EXTENSION_REQUIRED", p,
                 "extension " + shown((*names)[i]) + " is required but not in extensionsUsed");
      else if (name == "KHR_texture_basisu")
        c.refuse("QUATVIEW_UNSUPPORTED_REQUIRED_EXTENSION", p,
                 "the file requires KHR_texture_basisu (KTX2 textures), which quatview cannot decode: no Debian "
                 "package provides a Basis Universal transcoder");
      else if (!isDrawnExtension(name))
        c.refuse("QUATVIEW_UNSUPPORTED_REQUIRED_EXTENSION", p,
                 "the file requires " + shown((*names)[i]) + ", which quatview does not draw");
    }
  // KHR_mesh_quantization's formats cannot be read by a client that ignores it: the extension says it
  // must be required. Reported: quatview reads it either way.
  if (quantizationOptional)
    c.tolerate("NON_REQUIRED_EXTENSION", at("/extensionsUsed", usedAt),
               "KHR_mesh_quantization is used but not in extensionsRequired; it cannot be optional");
}

void checkBuffers(Checker& c, bool binary, bool hasBinChunk) {
  c.forEach("buffers", [&](const json& b, const std::string& p, std::size_t i) {
    c.integer(b, p, "byteLength", 1, std::numeric_limits<std::int64_t>::max(), true);
    const json* uri = c.string(b, p, "uri");
    if (!uri && binary && i == 0 && !hasBinChunk)
      c.refuse("BUFFER_MISSING_GLB_DATA", p, "refers to the GLB's BIN chunk, but the file has none");
  });
}

void checkBufferViews(Checker& c) {
  c.forEach("bufferViews", [&](const json& v, const std::string& p, std::size_t) {
    const auto buffer = c.index(v, p, "buffer", "buffers", true);
    const auto offset = c.integer(v, p, "byteOffset", 0).value_or(0);
    const auto length = c.integer(v, p, "byteLength", 1, std::numeric_limits<std::int64_t>::max(), true);
    if (const auto stride = c.integer(v, p, "byteStride", 4, 252)) {
      if (*stride % 4 != 0)
        c.refuse("VALUE_MULTIPLE_OF", at(p, "byteStride"),
                 "byteStride " + std::to_string(*stride) + " is not a multiple of 4");
      if (length && *stride > *length)
        c.refuse("BUFFER_VIEW_TOO_BIG_BYTE_STRIDE", at(p, "byteStride"),
                 "byteStride " + std::to_string(*stride) + " is greater than byteLength " + std::to_string(*length));
    }
    if (const json* target = c.member(v, p, "target", json::value_t::number_float))
      if (!isInteger(*target) || (asInt64(*target) != 34962 && asInt64(*target) != 34963))
        c.refuse("INVALID_GL_VALUE", at(p, "target"), "target " + shown(*target) + " is not 34962 or 34963");
    if (buffer && length) {
      const json* b = c.element("buffers", *buffer);
      const auto bl = b ? b->find("byteLength") : json::const_iterator();
      if (b && bl != b->end() && isInteger(*bl)) {
        const std::int64_t bufferLength = asInt64(*bl);
        if (offset > bufferLength || *length > bufferLength - offset)
          c.refuse("BUFFER_VIEW_TOO_LONG", p,
                   "bytes " + std::to_string(offset) + " + " + std::to_string(*length) + " do not fit buffers[" +
                       std::to_string(*buffer) + "] (" + std::to_string(bufferLength) + " bytes)");
      }
    }
  });
}

struct AccessorShape {
  std::int64_t componentType = 0;
  std::size_t components = 0;
  std::int64_t count = 0;
  bool valid = false;
  bool vector = false;  // VEC2-4 (not SCALAR or a matrix)
  bool normalized = false;
};

void checkAccessors(Checker& c, const std::set<std::size_t>& referenced, std::vector<AccessorShape>& shapes) {
  shapes.assign(c.size("accessors"), {});
  c.forEach("accessors", [&](const json& a, const std::string& p, std::size_t i) {
    const auto view = c.index(a, p, "bufferView", "bufferViews");
    const auto offset = c.integer(a, p, "byteOffset", 0);
    if (offset && !a.contains("bufferView"))
      c.refuse("UNSATISFIED_DEPENDENCY", at(p, "byteOffset"), "byteOffset needs a bufferView");
    const json* ct = c.member(a, p, "componentType", json::value_t::number_float, true);
    std::int64_t componentType = 0;
    if (ct) {
      componentType = isInteger(*ct) ? asInt64(*ct) : 0;
      if (componentSize(componentType) == 0) {
        c.refuse("INVALID_GL_VALUE", at(p, "componentType"),
                 "componentType " + shown(*ct) + " is not a glTF component type");
        componentType = 0;
      }
    }
    const auto count = c.integer(a, p, "count", 1, std::numeric_limits<std::int64_t>::max(), true);
    const json* type = c.string(a, p, "type", true);
    const std::size_t components = type ? componentCount(type->get<std::string>()) : 0;
    if (type && components == 0) {
      // The validator's warning; an accessor something reads cannot be read.
      if (referenced.count(i))
        c.refuse("VALUE_NOT_IN_LIST", at(p, "type"), shown(*type) + " is not SCALAR, VEC2-4 or MAT2-4");
      else
        c.warn("VALUE_NOT_IN_LIST", at(p, "type"), shown(*type) + " is not SCALAR, VEC2-4 or MAT2-4 (unused)");
    }
    if (const json* normalized = c.boolean(a, p, "normalized"))
      if (normalized->get<bool>() && (componentType == kUnsignedInt || componentType == kFloat))
        c.refuse("ACCESSOR_NORMALIZED_INVALID", at(p, "normalized"),
                 "only (u)byte and (u)short accessors can be normalized");
    for (const char* bound : {"min", "max"})
      if (const json* values = c.array(a, p, bound))
        if (components && values->size() != components)
          c.tolerate(
              "ARRAY_LENGTH_NOT_IN_LIST", at(p, bound),
              "has " + std::to_string(values->size()) + " elements; " + std::to_string(components) + " expected");
    const std::size_t size = componentSize(componentType);
    if (!count || !components || !size) return;
    const auto normalized = a.find("normalized");
    shapes[i] = {componentType,
                 components,
                 *count,
                 true,
                 type->get<std::string>().rfind("VEC", 0) == 0,
                 normalized != a.end() && normalized->is_boolean() && normalized->get<bool>()};
    const std::size_t elementSize = components * size;
    if (offset && *offset % static_cast<std::int64_t>(size) != 0)
      c.refuse(
          "ACCESSOR_OFFSET_ALIGNMENT", at(p, "byteOffset"),
          "byteOffset " + std::to_string(*offset) + " is not a multiple of the component size " + std::to_string(size));
    if (view) {
      const json* v = c.element("bufferViews", *view);
      if (v) {
        const auto vo = v->find("byteOffset");
        const std::int64_t viewOffset = vo != v->end() && isInteger(*vo) ? asInt64(*vo) : 0;
        const auto vl = v->find("byteLength");
        const auto vs = v->find("byteStride");
        const std::int64_t stride = vs != v->end() && isInteger(*vs) ? asInt64(*vs) : 0;
        const std::int64_t total = viewOffset + offset.value_or(0);
        if (total % static_cast<std::int64_t>(size) != 0)
          c.refuse("ACCESSOR_TOTAL_OFFSET_ALIGNMENT", p,
                   "total byteOffset " + std::to_string(total) + " is not a multiple of the component size " +
                       std::to_string(size));
        if (stride > 0 && stride < static_cast<std::int64_t>(elementSize))
          c.refuse("ACCESSOR_SMALL_BYTESTRIDE", p,
                   "bufferViews[" + std::to_string(*view) + "].byteStride " + std::to_string(stride) +
                       " is less than the element size " + std::to_string(elementSize));
        if (vl != v->end() && isInteger(*vl)) {
          const std::int64_t viewLength = asInt64(*vl);
          const std::int64_t step = stride > 0 ? stride : static_cast<std::int64_t>(elementSize);
          const std::int64_t o = offset.value_or(0);
          const bool fits = o <= viewLength && static_cast<std::int64_t>(elementSize) <= viewLength - o &&
                            (*count - 1) <= (viewLength - o - static_cast<std::int64_t>(elementSize)) / step;
          if (!fits)
            c.refuse("ACCESSOR_TOO_LONG", p,
                     "offset " + std::to_string(o) + ", " + std::to_string(*count) + " elements of " +
                         std::to_string(elementSize) + " bytes (stride " + std::to_string(step) +
                         ") do not fit bufferViews[" + std::to_string(*view) + "] (" + std::to_string(viewLength) +
                         " bytes)");
        }
      }
    }
    if (const json* sparse = c.object(a, p, "sparse")) {
      const std::string sp = at(p, "sparse");
      const auto sparseCount = c.integer(*sparse, sp, "count", 1, std::numeric_limits<std::int64_t>::max(), true);
      if (sparseCount && *sparseCount > *count)
        c.refuse(
            "ACCESSOR_SPARSE_COUNT_OUT_OF_RANGE", at(sp, "count"),
            "sparse count " + std::to_string(*sparseCount) + " is more than the accessor's " + std::to_string(*count));
      if (const json* indices = c.object(*sparse, sp, "indices", true)) {
        const std::string ip = at(sp, "indices");
        c.index(*indices, ip, "bufferView", "bufferViews", true);
        c.integer(*indices, ip, "byteOffset", 0);
        if (const auto t = c.integer(*indices, ip, "componentType", 0, 1 << 20, true))
          if (*t != kUnsignedByte && *t != kUnsignedShort && *t != kUnsignedInt)
            c.refuse("INVALID_GL_VALUE", at(ip, "componentType"),
                     "componentType " + std::to_string(*t) + " is not 5121, 5123 or 5125");
      }
      if (const json* values = c.object(*sparse, sp, "values", true)) {
        const std::string vp = at(sp, "values");
        c.index(*values, vp, "bufferView", "bufferViews", true);
        c.integer(*values, vp, "byteOffset", 0);
      }
    }
  });
}

void checkMeshes(Checker& c, const std::vector<AccessorShape>& shapes) {
  std::set<std::size_t> indexViews, vertexViews;
  // glTF 3.6.2.4: every element of vertex data starts at a multiple of 4 bytes in its buffer view
  // (MESH_PRIMITIVE_ACCESSOR_UNALIGNED). An attribute's offset or byteStride off that is refused;
  // a morph target's, or tightly packed elements of a size off that (VEC3 SHORT), are reported and
  // drawn: the builder reads them element by element.
  // A POSITION accessor, of a primitive or a morph target, defines its bounds.
  const auto checkBounds = [&](const json& index, const std::string& p) {
    const json* a = isInteger(index) && asInt64(index) >= 0
                        ? c.element("accessors", static_cast<std::size_t>(asInt64(index)))
                        : nullptr;
    if (a && (!a->contains("min") || !a->contains("max")))
      c.tolerate("MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS", p, "the POSITION accessor must define min and max");
  };
  const auto checkAligned = [&](std::size_t accessor, const AccessorShape& shape, const std::string& ap, bool target) {
    const json* a = c.element("accessors", accessor);
    const auto bv = a ? a->find("bufferView") : json::const_iterator();
    if (!a || bv == a->end() || !isInteger(*bv)) return;
    vertexViews.insert(static_cast<std::size_t>(asInt64(*bv)));
    const json* v = c.element("bufferViews", static_cast<std::size_t>(asInt64(*bv)));
    const auto ao = a->find("byteOffset");
    const std::int64_t accessorOffset = ao != a->end() && isInteger(*ao) ? asInt64(*ao) : 0;
    const auto vo = v ? v->find("byteOffset") : json::const_iterator();
    const std::int64_t viewOffset = v && vo != v->end() && isInteger(*vo) ? asInt64(*vo) : 0;
    const auto vs = v ? v->find("byteStride") : json::const_iterator();
    const std::int64_t stride = v && vs != v->end() && isInteger(*vs) ? asInt64(*vs) : 0;
    const std::string message =
        "vertex attribute data of accessors[" + std::to_string(accessor) + "] is not aligned to 4 bytes";
    const auto elementSize = static_cast<std::int64_t>(shape.components * componentSize(shape.componentType));
    if ((accessorOffset + viewOffset) % 4 != 0 || stride % 4 != 0)
      c.add(Severity::Error, !target, "MESH_PRIMITIVE_ACCESSOR_UNALIGNED", ap, message);
    else if (stride == 0 && shape.count > 1 && elementSize % 4 != 0)
      c.tolerate("MESH_PRIMITIVE_ACCESSOR_UNALIGNED", ap,
                 message + " (packed elements of " + std::to_string(elementSize) + " bytes)");
  };
  c.forEach("meshes", [&](const json& m, const std::string& p, std::size_t) {
    const json* primitives = c.array(m, p, "primitives", true);
    if (!primitives) return;
    if (primitives->empty()) c.tolerate("EMPTY_ENTITY", at(p, "primitives"), "a mesh needs at least one primitive");
    for (std::size_t k = 0; k < primitives->size(); ++k) {
      const std::string pp = at(at(p, "primitives"), k);
      const json& prim = (*primitives)[k];
      if (!prim.is_object()) {
        c.refuse("TYPE_MISMATCH", pp, shown(prim) + " is not an object");
        continue;
      }
      if (const auto mode = c.integer(prim, pp, "mode", 0, 6)) (void)mode;
      c.index(prim, pp, "material", "materials");
      std::int64_t vertexCount = -1;
      if (const json* attributes = c.object(prim, pp, "attributes", true)) {
        // Counts are compared with POSITION's (the validator's reference), else with the first attribute's.
        if (const auto position = attributes->find("POSITION"); position != attributes->end() && isInteger(*position))
          if (const auto a = static_cast<std::size_t>(asInt64(*position)); a < shapes.size() && shapes[a].valid)
            vertexCount = shapes[a].count;
        if (const auto position = attributes->find("POSITION"); position != attributes->end())
          checkBounds(*position, at(at(pp, "attributes"), "POSITION"));
        for (auto it = attributes->begin(); it != attributes->end(); ++it) {
          const std::string ap = at(at(pp, "attributes"), it.key());
          const auto accessor = c.indexValue(*it, ap, "accessors");
          if (!accessor || !shapes[*accessor].valid) continue;
          const AccessorShape& shape = shapes[*accessor];
          if (vertexCount < 0)
            vertexCount = shape.count;
          else if (shape.count != vertexCount)
            c.refuse("MESH_PRIMITIVE_UNEQUAL_ACCESSOR_COUNT", ap,
                     "accessors[" + std::to_string(*accessor) + "] has " + std::to_string(shape.count) +
                         " elements, another attribute " + std::to_string(vertexCount));
          if (shape.componentType == kUnsignedInt)
            c.refuse("MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_UNSIGNED_INT", ap, "vertex attributes cannot be UNSIGNED_INT");
          checkAligned(*accessor, shape, ap, false);
        }
      }
      if (const auto indices = c.index(prim, pp, "indices", "accessors")) {
        const AccessorShape& shape = shapes[*indices];
        if (shape.valid &&
            (shape.components != 1 || (shape.componentType != kUnsignedByte && shape.componentType != kUnsignedShort &&
                                       shape.componentType != kUnsignedInt)))
          c.refuse("MESH_PRIMITIVE_INDICES_ACCESSOR_INVALID_FORMAT", at(pp, "indices"),
                   "indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
        if (const json* a = c.element("accessors", *indices)) {
          // Without a bufferView the indices are zeros (glTF 3.6.2.3), as the builder reads them.
          const auto bv = a->find("bufferView");
          if (bv != a->end() && isInteger(*bv)) {
            const auto view = static_cast<std::size_t>(asInt64(*bv));
            indexViews.insert(view);
            const json* v = c.element("bufferViews", view);
            if (v && v->contains("byteStride")) {
              c.refuse("MESH_PRIMITIVE_INDICES_ACCESSOR_WITH_BYTESTRIDE", at(pp, "indices"),
                       "bufferViews[" + std::to_string(view) + "] of the indices has a byteStride");
              c.refuse("BUFFER_VIEW_INVALID_BYTE_STRIDE", at(at("/bufferViews", view), "byteStride"),
                       "only buffer views of vertex data can have a byteStride (this one holds indices)");
            }
          }
          if (a->contains("sparse"))
            c.refuse("QUATVIEW_SPARSE_INDICES", at(pp, "indices"), "index accessors cannot be sparse");
        }
      }
      if (const json* targets = c.array(prim, pp, "targets"))
        for (std::size_t t = 0; t < targets->size(); ++t) {
          if (!(*targets)[t].is_object()) {
            c.refuse("TYPE_MISMATCH", at(at(pp, "targets"), t), shown((*targets)[t]) + " is not an object");
            continue;
          }
          for (auto it = (*targets)[t].begin(); it != (*targets)[t].end(); ++it) {
            const std::string tp = at(at(at(pp, "targets"), t), it.key());
            if (const auto accessor = c.indexValue(*it, tp, "accessors"); accessor && shapes[*accessor].valid)
              checkAligned(*accessor, shapes[*accessor], tp, true);
            if (it.key() == "POSITION") checkBounds(*it, tp);
          }
        }
    }
    if (const json* weights = c.array(m, p, "weights"))
      for (std::size_t w = 0; w < weights->size(); ++w)
        if (!(*weights)[w].is_number())
          c.refuse("ARRAY_TYPE_MISMATCH", at(p, "weights"),
                   "element " + std::to_string(w) + " (" + shown((*weights)[w]) + ") is not a number");
  });
}

// A column-major matrix whose last row is (0, 0, 0, 1) and whose upper 3x3 is a rotation times a
// positive or negative scale along its own axes (columns orthogonal): decomposable into T * R * S.
bool isTrsDecomposable(const json& m) {
  glm::dmat4 matrix;
  for (int i = 0; i < 16; ++i) matrix[i / 4][i % 4] = m[static_cast<std::size_t>(i)].get<double>();
  const double eps = 1e-5;
  if (std::abs(matrix[0][3]) > eps || std::abs(matrix[1][3]) > eps || std::abs(matrix[2][3]) > eps ||
      std::abs(matrix[3][3] - 1.0) > eps)
    return false;
  const glm::dvec3 x(matrix[0]), y(matrix[1]), z(matrix[2]);
  const double lx = glm::length(x), ly = glm::length(y), lz = glm::length(z);
  if (lx == 0 || ly == 0 || lz == 0) return true;  // a zero scale hides the object: still TRS
  const double xy = std::abs(glm::dot(x, y)) / (lx * ly), yz = std::abs(glm::dot(y, z)) / (ly * lz),
               zx = std::abs(glm::dot(z, x)) / (lz * lx);
  return xy < 1e-4 && yz < 1e-4 && zx < 1e-4;
}

void checkNodes(Checker& c) {
  const std::size_t count = c.size("nodes");
  std::vector<long> parent(count, -1);
  c.forEach("nodes", [&](const json& n, const std::string& p, std::size_t i) {
    c.index(n, p, "mesh", "meshes");
    c.index(n, p, "camera", "cameras");
    if (c.index(n, p, "skin", "skins") && !n.contains("mesh"))
      c.tolerate("UNSATISFIED_DEPENDENCY", at(p, "skin"), "a skin needs a mesh on the same node");
    const json* matrix = c.numbers(n, p, "matrix", 16);
    const json* t = c.numbers(n, p, "translation", 3);
    const json* r = c.numbers(n, p, "rotation", 4);
    const json* s = c.numbers(n, p, "scale", 3);
    if (matrix && (n.contains("translation") || n.contains("rotation") || n.contains("scale")))
      c.refuse("NODE_MATRIX_TRS", at(p, "matrix"),
               "a node has either a matrix or translation/rotation/scale, not both");
    else if (matrix && !isTrsDecomposable(*matrix))
      c.refuse("NODE_MATRIX_NON_TRS", at(p, "matrix"),
               "the matrix is not decomposable into translation, rotation and scale");
    (void)t;
    (void)s;
    if (r) {
      double norm = 0;
      for (const json& v : *r) norm += v.get<double>() * v.get<double>();
      norm = std::sqrt(norm);
      if (norm == 0)
        c.refuse("ROTATION_NON_UNIT", at(p, "rotation"), "is a zero quaternion");
      else if (std::abs(norm - 1.0) > 5e-4)
        c.tolerate("ROTATION_NON_UNIT", at(p, "rotation"), "is not a unit quaternion; normalised");
    }
    if (const json* children = c.array(n, p, "children"))
      for (std::size_t k = 0; k < children->size(); ++k) {
        const auto child = c.indexValue((*children)[k], at(at(p, "children"), k), "nodes");
        if (!child) continue;
        if (parent[*child] >= 0)
          c.refuse(parent[*child] == static_cast<long>(i) ? "DUPLICATE_ELEMENTS" : "NODE_PARENT_OVERRIDE",
                   at(at(p, "children"), k), "node " + std::to_string(*child) + " has more than one parent");
        else
          parent[*child] = static_cast<long>(i);
      }
    if (const json* weights = c.array(n, p, "weights"))
      for (std::size_t w = 0; w < weights->size(); ++w)
        if (!(*weights)[w].is_number())
          c.refuse("ARRAY_TYPE_MISMATCH", at(p, "weights"),
                   "element " + std::to_string(w) + " (" + shown((*weights)[w]) + ") is not a number");
  });
  // Loops: follow parents from every node; a walk longer than the node count is a cycle.
  std::vector<char> state(count, 0);  // 0 unvisited, 1 on the current walk, 2 done
  for (std::size_t start = 0; start < count; ++start) {
    std::vector<std::size_t> walk;
    long n = static_cast<long>(start);
    while (n >= 0 && state[static_cast<std::size_t>(n)] == 0) {
      state[static_cast<std::size_t>(n)] = 1;
      walk.push_back(static_cast<std::size_t>(n));
      n = parent[static_cast<std::size_t>(n)];
    }
    if (n >= 0 && state[static_cast<std::size_t>(n)] == 1)
      c.refuse("NODE_LOOP", at("/nodes", static_cast<std::size_t>(n)),
               "node " + std::to_string(n) + " is its own ancestor (a cycle)");
    for (std::size_t w : walk) state[w] = 2;
  }
  c.forEach("scenes", [&](const json& s, const std::string& p, std::size_t) {
    if (const json* nodes = c.array(s, p, "nodes"))
      for (std::size_t k = 0; k < nodes->size(); ++k) {
        const auto node = c.indexValue((*nodes)[k], at(at(p, "nodes"), k), "nodes");
        if (node && parent[*node] >= 0)
          c.refuse("SCENE_NON_ROOT_NODE", at(at(p, "nodes"), k),
                   "node " + std::to_string(*node) + " is not a root node");
      }
  });
  c.index(c.root(), "", "scene", "scenes");
}

void checkTextureInfo(Checker& c, const json& o, const std::string& p, const char* key) {
  const json* info = c.object(o, p, key);
  if (!info) return;
  const std::string ip = at(p, key);
  c.index(*info, ip, "index", "textures", true);
  c.integer(*info, ip, "texCoord", 0, 1 << 20);
  c.number(*info, ip, "scale");
  c.number(*info, ip, "strength", 0, 1);
  const auto extensions = info->find("extensions");
  if (extensions == info->end() || !extensions->is_object()) return;
  const auto transform = extensions->find("KHR_texture_transform");
  if (transform == extensions->end() || !transform->is_object()) return;  // checkExtensionTypes reported it
  const std::string tp = at(at(ip, "extensions"), "KHR_texture_transform");
  c.numbers(*transform, tp, "offset", 2);
  c.number(*transform, tp, "rotation");
  c.numbers(*transform, tp, "scale", 2);
  c.integer(*transform, tp, "texCoord", 0, 1 << 20);
}

// The properties of the material extensions quatview draws, as their JSON schemas give them. Each
// one present is checked as the validator checks it (TYPE_MISMATCH, ARRAY_LENGTH_NOT_IN_LIST,
// ARRAY_TYPE_MISMATCH, VALUE_NOT_IN_RANGE for a number or an array's element, and a textureInfo's own
// rules); the builder reads them trusting that.
enum class PropertyShape { Number, Color3, Color4, Texture, NormalTexture };
struct ExtensionProperty {
  const char* extension;
  const char* key;
  PropertyShape shape;
  double min = -kInfinity, max = kInfinity;
  bool minExclusive = false;  // a number > min
  bool orZero = false;        // 0 is allowed below min (KHR_materials_ior)
};
constexpr const char* kClearcoat = "KHR_materials_clearcoat";
constexpr const char* kSheen = "KHR_materials_sheen";
constexpr const char* kIridescence = "KHR_materials_iridescence";
constexpr const char* kDiffuseTransmission = "KHR_materials_diffuse_transmission";
constexpr const char* kSpecularGlossiness = "KHR_materials_pbrSpecularGlossiness";
using Shape = PropertyShape;
const ExtensionProperty kExtensionProperties[] = {
    {"KHR_materials_anisotropy", "anisotropyStrength", Shape::Number, 0, 1},
    {"KHR_materials_anisotropy", "anisotropyRotation", Shape::Number},
    {"KHR_materials_anisotropy", "anisotropyTexture", Shape::Texture},
    {kClearcoat, "clearcoatFactor", Shape::Number, 0, 1},
    {kClearcoat, "clearcoatTexture", Shape::Texture},
    {kClearcoat, "clearcoatRoughnessFactor", Shape::Number, 0, 1},
    {kClearcoat, "clearcoatRoughnessTexture", Shape::Texture},
    {kClearcoat, "clearcoatNormalTexture", Shape::NormalTexture},
    {kDiffuseTransmission, "diffuseTransmissionFactor", Shape::Number, 0, 1},
    {kDiffuseTransmission, "diffuseTransmissionTexture", Shape::Texture},
    {kDiffuseTransmission, "diffuseTransmissionColorFactor", Shape::Color3, 0, 1},
    {kDiffuseTransmission, "diffuseTransmissionColorTexture", Shape::Texture},
    {"KHR_materials_dispersion", "dispersion", Shape::Number, 0},
    {"KHR_materials_emissive_strength", "emissiveStrength", Shape::Number, 0},
    {"KHR_materials_ior", "ior", Shape::Number, 1, kInfinity, false, true},
    {kIridescence, "iridescenceFactor", Shape::Number, 0, 1},
    {kIridescence, "iridescenceTexture", Shape::Texture},
    {kIridescence, "iridescenceIor", Shape::Number, 1},
    {kIridescence, "iridescenceThicknessMinimum", Shape::Number, 0},
    {kIridescence, "iridescenceThicknessMaximum", Shape::Number, 0},
    {kIridescence, "iridescenceThicknessTexture", Shape::Texture},
    {kSpecularGlossiness, "diffuseFactor", Shape::Color4, 0, 1},
    {kSpecularGlossiness, "diffuseTexture", Shape::Texture},
    {kSpecularGlossiness, "specularFactor", Shape::Color3, 0, 1},
    {kSpecularGlossiness, "glossinessFactor", Shape::Number, 0, 1},
    {kSpecularGlossiness, "specularGlossinessTexture", Shape::Texture},
    {kSheen, "sheenColorFactor", Shape::Color3, 0, 1},
    {kSheen, "sheenColorTexture", Shape::Texture},
    {kSheen, "sheenRoughnessFactor", Shape::Number, 0, 1},
    {kSheen, "sheenRoughnessTexture", Shape::Texture},
    {"KHR_materials_specular", "specularFactor", Shape::Number, 0, 1},
    {"KHR_materials_specular", "specularTexture", Shape::Texture},
    {"KHR_materials_specular", "specularColorFactor", Shape::Color3, 0},
    {"KHR_materials_specular", "specularColorTexture", Shape::Texture},
    {"KHR_materials_transmission", "transmissionFactor", Shape::Number, 0, 1},
    {"KHR_materials_transmission", "transmissionTexture", Shape::Texture},
    {"KHR_materials_volume", "thicknessFactor", Shape::Number, 0},
    {"KHR_materials_volume", "thicknessTexture", Shape::Texture},
    {"KHR_materials_volume", "attenuationDistance", Shape::Number, 0, kInfinity, true},
    {"KHR_materials_volume", "attenuationColor", Shape::Color3, 0, 1},
};

bool inRange(const ExtensionProperty& property, double v) {
  if (property.orZero && v == 0) return true;
  return (property.minExclusive ? v > property.min : v >= property.min) && v <= property.max;
}

// "from 0 to 1", "greater than 0", "0 or at least 1".
std::string rangeText(const ExtensionProperty& property) {
  if (property.minExclusive) return "greater than " + numberText(property.min);
  if (property.orZero) return "0 or at least " + numberText(property.min);
  if (property.max == kInfinity) return "at least " + numberText(property.min);
  return "from " + numberText(property.min) + " to " + numberText(property.max);
}

void checkExtensionProperty(Checker& c, const ExtensionProperty& property, const json& ext, const std::string& ep) {
  const auto outOfRange = [&](const json& v, const std::string& pointer) {
    c.refuse("VALUE_NOT_IN_RANGE", pointer, "value " + shown(v) + " is out of range: must be " + rangeText(property));
  };
  switch (property.shape) {
    case Shape::Number:
      if (const json* v = c.member(ext, ep, property.key, json::value_t::number_float))
        if (!inRange(property, v->get<double>())) outOfRange(*v, at(ep, property.key));
      return;
    case Shape::Color3:
    case Shape::Color4:
      if (const json* a = c.numbers(ext, ep, property.key, property.shape == Shape::Color3 ? 3 : 4))
        for (std::size_t i = 0; i < a->size(); ++i)
          if (!inRange(property, (*a)[i].get<double>())) outOfRange((*a)[i], at(at(ep, property.key), i));
      return;
    case Shape::Texture:
    case Shape::NormalTexture: checkTextureInfo(c, ext, ep, property.key); return;
  }
}

// The Khronos glTF-Validator (2.0.0-dev.3.10) reads every one of these extensions but diffuse
// transmission: a file whose diffuse transmission is wrong is valid to it, so it loads, drawn without
// that extension, with a warning. True when it is drawn without.
bool checkMaterialExtensions(Checker& c, const json& material, const std::string& p) {
  const auto extensions = material.find("extensions");
  if (extensions == material.end() || !extensions->is_object()) return false;
  bool withoutDiffuseTransmission = false;
  for (const ExtensionProperty& property : kExtensionProperties) {
    const auto ext = extensions->find(property.extension);
    if (ext == extensions->end() || !ext->is_object() || !ext->contains(property.key)) continue;
    const std::string ep = at(at(p, "extensions"), property.extension);
    if (property.extension == std::string_view(kDiffuseTransmission)) {
      std::vector<Issue> found;
      Checker quiet(c.root(), found);
      checkExtensionProperty(quiet, property, *ext, ep);
      for (const Issue& issue : found)  // the validator's code in the message, quatview's as the code
        c.warn("QUATVIEW_DIFFUSE_TRANSMISSION_INVALID", issue.pointer,
               issue.message + " (" + issue.code + "); drawn without " + property.extension);
      withoutDiffuseTransmission = withoutDiffuseTransmission || !found.empty();
      continue;
    }
    checkExtensionProperty(c, property, *ext, ep);
  }
  return withoutDiffuseTransmission;
}

void checkMaterials(Checker& c) {
  c.forEach("materials", [&](const json& m, const std::string& p, std::size_t index) {
    if (const json* pbr = c.object(m, p, "pbrMetallicRoughness")) {
      const std::string pp = at(p, "pbrMetallicRoughness");
      if (const json* factor = c.numbers(*pbr, pp, "baseColorFactor", 4))
        for (std::size_t i = 0; i < 4; ++i)
          if (!((*factor)[i].get<double>() >= 0 && (*factor)[i].get<double>() <= 1))
            c.refuse("VALUE_NOT_IN_RANGE", at(at(pp, "baseColorFactor"), i),
                     "value " + shown((*factor)[i]) + " is out of range");
      checkTextureInfo(c, *pbr, pp, "baseColorTexture");
      checkTextureInfo(c, *pbr, pp, "metallicRoughnessTexture");
      c.number(*pbr, pp, "metallicFactor", 0, 1);
      c.number(*pbr, pp, "roughnessFactor", 0, 1);
    }
    checkTextureInfo(c, m, p, "normalTexture");
    checkTextureInfo(c, m, p, "occlusionTexture");
    checkTextureInfo(c, m, p, "emissiveTexture");
    c.numbers(m, p, "emissiveFactor", 3);
    if (const json* mode = c.string(m, p, "alphaMode")) {
      const std::string v = mode->get<std::string>();
      if (v != "OPAQUE" && v != "MASK" && v != "BLEND")
        c.refuse("VALUE_NOT_IN_LIST", at(p, "alphaMode"), shown(*mode) + " is not OPAQUE, MASK or BLEND");
    }
    c.number(m, p, "alphaCutoff", 0);
    c.boolean(m, p, "doubleSided");
    bool withoutDiffuseTransmission = checkMaterialExtensions(c, m, p);
    // KHR_materials_diffuse_transmission's exclusions: drawn without it.
    if (const auto ext = m.find("extensions");
        ext != m.end() && ext->is_object() && ext->contains("KHR_materials_diffuse_transmission"))
      for (const char* excluded : {"KHR_materials_pbrSpecularGlossiness", "KHR_materials_unlit"})
        if (ext->contains(excluded)) {
          c.warn("QUATVIEW_DIFFUSE_TRANSMISSION_EXCLUDED",
                 at(at(p, "extensions"), "KHR_materials_diffuse_transmission"),
                 std::string("must not be used with ") + excluded + "; drawn without it");
          withoutDiffuseTransmission = true;
        }
    if (withoutDiffuseTransmission) {
      std::vector<bool>& without = c.facts().withoutDiffuseTransmission;
      without.resize(std::max(without.size(), index + 1), false);
      without[index] = true;
    }
    // KHR_materials_dispersion spreads the volume's refraction: without KHR_materials_volume it has none.
    if (const json* extensions = c.object(m, p, "extensions"))
      if (extensions->contains("KHR_materials_dispersion") && !extensions->contains("KHR_materials_volume"))
        c.warn("QUATVIEW_DISPERSION_WITHOUT_VOLUME", at(at(p, "extensions"), "KHR_materials_dispersion"),
               "dispersion acts through KHR_materials_volume, which this material does not have; not drawn");
  });
}

void checkTexturesImagesSamplers(Checker& c) {
  c.forEach("samplers", [&](const json& s, const std::string& p, std::size_t) {
    const auto gl = [&](const char* key, std::initializer_list<std::int64_t> allowed) {
      if (const auto v = c.integer(s, p, key, std::numeric_limits<std::int64_t>::min()))
        if (std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
          c.refuse("INVALID_GL_VALUE", at(p, key),
                   std::string(key) + " " + std::to_string(*v) + " is not a valid value");
    };
    gl("magFilter", {9728, 9729});
    gl("minFilter", {9728, 9729, 9984, 9985, 9986, 9987});
    gl("wrapS", {33071, 33648, 10497});
    gl("wrapT", {33071, 33648, 10497});
  });
  c.forEach("textures", [&](const json& t, const std::string& p, std::size_t) {
    c.index(t, p, "sampler", "samplers");
    if (const auto source = c.index(t, p, "source", "images"))
      if (const json* image = c.element("images", *source)) {
        const auto mime = image->find("mimeType");
        if (mime != image->end() && mime->is_string() && *mime != "image/png" && *mime != "image/jpeg")
          c.refuse("TEXTURE_INVALID_IMAGE_MIME_TYPE", at(p, "source"),
                   "images[" + std::to_string(*source) + "] has MIME type " + shown(*mime) +
                       "; a texture source must be image/png or image/jpeg");
      }
  });
  c.forEach("images", [&](const json& im, const std::string& p, std::size_t) {
    const json* uri = c.string(im, p, "uri");
    const auto view = c.index(im, p, "bufferView", "bufferViews");
    const json* mime = c.string(im, p, "mimeType");
    if (uri && im.contains("bufferView"))
      c.refuse("ONE_OF_MISMATCH", p, "an image has either a uri or a bufferView, not both");
    if (!uri && !im.contains("bufferView")) c.refuse("ONE_OF_MISMATCH", p, "an image needs a uri or a bufferView");
    if (view && !mime) c.refuse("UNSATISFIED_DEPENDENCY", p, "an image in a bufferView needs a mimeType");
    if (mime) {
      const std::string m = mime->get<std::string>();
      if (m != "image/png" && m != "image/jpeg" && !enabledByExtension(c.root(), m))
        c.warn("VALUE_NOT_IN_LIST", at(p, "mimeType"), shown(*mime) + " is not image/png or image/jpeg");
    }
  });
}

std::optional<std::size_t> indexAt(const json& object, const char* key);

// The value at RFC 6901 `tokens` of `root`, and the object holding it; nullptr for what is not there.
struct Resolved {
  const json* value = nullptr;
  const json* parent = nullptr;
};
Resolved resolve(const json& root, const std::vector<std::string>& tokens) {
  Resolved r{&root, nullptr};
  for (const std::string& token : tokens) {
    r.parent = r.value;
    const json* next = nullptr;
    if (r.value && r.value->is_object()) {
      const auto it = r.value->find(token);
      if (it != r.value->end()) next = &*it;
    } else if (r.value && r.value->is_array() && !token.empty() && token.size() < 10 &&
               token.find_first_not_of("0123456789") == std::string::npos && (token.size() == 1 || token[0] != '0')) {
      const std::size_t i = std::stoul(token);
      if (i < r.value->size()) next = &(*r.value)[i];
    }
    r.value = next;
  }
  return r;
}

// The accessor type a value of `components` floats is animated by (KHR_animation_pointer's table).
const char* accessorTypeFor(int components) {
  switch (components) {
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    default: return "SCALAR";  // one float, and node weights (a float[])
  }
}

// A KHR_animation_pointer channel: its pointer well formed (the validator's PATTERN_MISMATCH), naming a
// property the file has (or one with a default inside an object it has), with an output accessor of the
// property's type; a property quatview does not draw is ignored with a warning.
void checkAnimationPointer(Checker& c, const json& animation, const json& channel, const json& target,
                           const std::string& cp) {
  const std::string tp = at(cp, "target");
  const auto extensions = target.find("extensions");
  const auto extension = extensions != target.end() && extensions->is_object()
                             ? extensions->find("KHR_animation_pointer")
                             : json::const_iterator();
  if (extensions == target.end() || !extensions->is_object() || extension == extensions->end()) {
    c.warn("QUATVIEW_ANIMATION_POINTER_MISSING", cp,
           "target.path is \"pointer\" without a KHR_animation_pointer pointer; channel ignored");
    return;
  }
  const std::string ep = at(at(tp, "extensions"), "KHR_animation_pointer");
  if (!extension->is_object()) {
    c.refuse("TYPE_MISMATCH", ep, shown(*extension) + " is not an object");
    return;
  }
  const json* text = c.string(*extension, ep, "pointer", true);
  if (!text) return;
  const std::string pointer = text->get<std::string>();
  const auto tokens = pointerTokens(pointer);
  if (!tokens) {
    c.refuse("PATTERN_MISMATCH", at(ep, "pointer"), shown(*text) + " is not a JSON pointer (RFC 6901)");
    return;
  }
  const Resolved found = resolve(c.root(), *tokens);
  const auto match = matchPointer(*tokens);
  if (!match) {
    // Beyond the table quatview cannot tell a property with a default from none: inside an object the
    // file has, the pointer may be valid.
    if (found.value || (found.parent && found.parent->is_object()))
      c.warn("QUATVIEW_ANIMATION_POINTER_NOT_DRAWN", cp,
             shown(*text) + " is not a property quatview draws; channel ignored");
    else
      c.refuse("QUATVIEW_ANIMATION_POINTER_UNRESOLVED", cp, shown(*text) + " names nothing in the file");
    return;
  }
  const PointerProperty& property = *match->property;
  const bool inObject = found.parent && found.parent->is_object();
  // A node's weights default to its mesh's (glTF 3.7.2.2).
  const bool defaulted =
      inObject &&
      (property.hasDefault || (property.field == AnimationField::NodeWeights && found.parent->contains("mesh")));
  if (!found.value && !defaulted) {
    c.refuse("QUATVIEW_ANIMATION_POINTER_UNRESOLVED", cp,
             shown(*text) + (found.parent && found.parent->is_object() ? " is not in the file and has no default"
                                                                       : " names nothing in the file"));
    return;
  }
  // The sampler's output accessor, when the rest of the pre-pass found it sound.
  const auto sampler = indexAt(channel, "sampler");
  const auto samplers = animation.find("samplers");
  if (!sampler || samplers == animation.end() || !samplers->is_array() || *sampler >= samplers->size()) return;
  const json& s = (*samplers)[*sampler];
  const auto output = s.is_object() ? indexAt(s, "output") : std::nullopt;
  const json* accessor = output ? c.element("accessors", *output) : nullptr;
  const auto type = accessor ? accessor->find("type") : json::const_iterator();
  if (!accessor || type == accessor->end() || !type->is_string()) return;
  const char* wanted = accessorTypeFor(property.components);
  if (type->get<std::string>() != wanted)
    c.refuse("QUATVIEW_ANIMATION_POINTER_TYPE", cp,
             shown(*text) + " takes " + wanted + " values; the sampler's output accessor is " + shown(*type));
}

void checkCamerasSkinsAnimations(Checker& c) {
  c.forEach("cameras", [&](const json& cam, const std::string& p, std::size_t) {
    const json* type = c.string(cam, p, "type", true);
    if (!type) return;
    const std::string t = type->get<std::string>();
    if (t == "perspective") {
      if (const json* persp = c.object(cam, p, "perspective", true)) {
        const std::string pp = at(p, "perspective");
        c.number(*persp, pp, "yfov", std::numeric_limits<double>::min(), kInfinity, true);
        const auto znear = c.number(*persp, pp, "znear", std::numeric_limits<double>::min(), kInfinity, true);
        const auto zfar = c.number(*persp, pp, "zfar", std::numeric_limits<double>::min());
        if (znear && zfar && *zfar <= *znear)
          c.refuse("CAMERA_ZFAR_LEQUAL_ZNEAR", at(pp, "zfar"), "zfar must be greater than znear");
        c.number(*persp, pp, "aspectRatio", std::numeric_limits<double>::min());
      }
    } else if (t == "orthographic") {
      if (const json* ortho = c.object(cam, p, "orthographic", true)) {
        const std::string op = at(p, "orthographic");
        for (const char* key : {"xmag", "ymag"})
          if (const auto v = c.number(*ortho, op, key, -kInfinity, kInfinity, true))
            if (*v == 0) c.refuse("CAMERA_XMAG_YMAG_ZERO", at(op, key), "xmag and ymag must not be zero");
        const auto znear = c.number(*ortho, op, "znear", 0, kInfinity, true);
        const auto zfar = c.number(*ortho, op, "zfar", std::numeric_limits<double>::min(), kInfinity, true);
        if (znear && zfar && *zfar <= *znear)
          c.refuse("CAMERA_ZFAR_LEQUAL_ZNEAR", at(op, "zfar"), "zfar must be greater than znear");
      }
    } else {
      c.refuse("VALUE_NOT_IN_LIST", at(p, "type"), shown(*type) + " is not perspective or orthographic");
    }
  });
  c.forEach("skins", [&](const json& s, const std::string& p, std::size_t) {
    c.index(s, p, "inverseBindMatrices", "accessors");
    c.index(s, p, "skeleton", "nodes");
    if (const json* joints = c.array(s, p, "joints", true))
      for (std::size_t k = 0; k < joints->size(); ++k) c.indexValue((*joints)[k], at(at(p, "joints"), k), "nodes");
  });
  c.forEach("animations", [&](const json& a, const std::string& p, std::size_t) {
    const json* samplers = c.array(a, p, "samplers", true);
    const std::size_t samplerCount = samplers ? samplers->size() : 0;
    if (samplers)
      for (std::size_t k = 0; k < samplers->size(); ++k) {
        const std::string sp = at(at(p, "samplers"), k);
        const json& sampler = (*samplers)[k];
        if (!sampler.is_object()) {
          c.refuse("TYPE_MISMATCH", sp, shown(sampler) + " is not an object");
          continue;
        }
        c.index(sampler, sp, "input", "accessors", true);
        c.index(sampler, sp, "output", "accessors", true);
        if (const json* interpolation = c.string(sampler, sp, "interpolation")) {
          const std::string v = interpolation->get<std::string>();
          if (v != "LINEAR" && v != "STEP" && v != "CUBICSPLINE")
            c.refuse("VALUE_NOT_IN_LIST", at(sp, "interpolation"),
                     shown(*interpolation) + " is not LINEAR, STEP or CUBICSPLINE");
        }
      }
    if (const json* channels = c.array(a, p, "channels", true))
      for (std::size_t k = 0; k < channels->size(); ++k) {
        const std::string cp = at(at(p, "channels"), k);
        const json& channel = (*channels)[k];
        if (!channel.is_object()) {
          c.refuse("TYPE_MISMATCH", cp, shown(channel) + " is not an object");
          continue;
        }
        if (const json* sampler = channel.contains("sampler") ? &channel["sampler"] : nullptr) {
          if (!isInteger(*sampler))
            c.refuse("TYPE_MISMATCH", at(cp, "sampler"), shown(*sampler) + " is not an integer index");
          else if (asInt64(*sampler) < 0)
            c.refuse("INVALID_INDEX", at(cp, "sampler"), shown(*sampler) + " is not a valid index");
          else if (static_cast<std::uint64_t>(asInt64(*sampler)) >= samplerCount)
            c.refuse("UNRESOLVED_REFERENCE", at(cp, "sampler"),
                     "refers to samplers[" + shown(*sampler) + "] of this animation, which has " +
                         std::to_string(samplerCount));
        } else {
          c.refuse("UNDEFINED_PROPERTY", cp, "property \"sampler\" must be defined");
        }
        if (const json* target = c.object(channel, cp, "target", true)) {
          const std::string tp = at(cp, "target");
          c.index(*target, tp, "node", "nodes");
          if (const json* path = c.string(*target, tp, "path", true)) {
            const std::string v = path->get<std::string>();
            if (v == "pointer") checkAnimationPointer(c, a, channel, *target, cp);
            if (v == "pointer" && target->contains("node"))
              c.tolerate("KHR_ANIMATION_POINTER_ANIMATION_CHANNEL_TARGET_NODE",
                         at(at(tp, "extensions"), "KHR_animation_pointer"),
                         "a KHR_animation_pointer channel must not define target.node");
            if (v != "translation" && v != "rotation" && v != "scale" && v != "weights" && v != "pointer")
              c.refuse("VALUE_NOT_IN_LIST", at(tp, "path"),
                       shown(*path) + " is not translation, rotation, scale or weights");
          }
        }
      }
  });
}

// The integer at `key` of `object`, when it is one.
std::optional<std::size_t> indexAt(const json& object, const char* key) {
  const auto it = object.find(key);
  if (it == object.end() || !isInteger(*it) || asInt64(*it) < 0) return std::nullopt;
  return static_cast<std::size_t>(asInt64(*it));
}

// Calls each(primitive, attributes, pointer) for every primitive (an object with an attributes object)
// of every mesh.
template <typename Each>
void forEachPrimitive(Checker& c, Each&& each) {
  c.forEach("meshes", [&](const json& m, const std::string& p, std::size_t) {
    const auto primitives = m.find("primitives");
    if (primitives == m.end() || !primitives->is_array()) return;
    for (std::size_t k = 0; k < primitives->size(); ++k) {
      const json& prim = (*primitives)[k];
      const auto attributes = prim.is_object() ? prim.find("attributes") : json::const_iterator();
      if (prim.is_object() && attributes != prim.end() && attributes->is_object())
        each(prim, *attributes, at(at(p, "primitives"), k));
    }
  });
}

// Accessors something reads: a primitive's attributes, indices and targets, a node's instance
// attributes, a skin's inverse bind matrices, an animation sampler's input and output.
std::set<std::size_t> referencedAccessors(const json& root) {
  std::set<std::size_t> out;
  const auto each = [&](const char* name, auto&& visit) {
    const auto items = root.find(name);
    if (items != root.end() && items->is_array())
      for (const json& item : *items)
        if (item.is_object()) visit(item);
  };
  const auto values = [&](const json& object) {
    if (object.is_object())
      for (const json& v : object)
        if (isInteger(v) && asInt64(v) >= 0) out.insert(static_cast<std::size_t>(asInt64(v)));
  };
  each("meshes", [&](const json& mesh) {
    const auto primitives = mesh.find("primitives");
    if (primitives == mesh.end() || !primitives->is_array()) return;
    for (const json& primitive : *primitives) {
      if (!primitive.is_object()) continue;
      if (const auto attributes = primitive.find("attributes"); attributes != primitive.end()) values(*attributes);
      if (const auto indices = indexAt(primitive, "indices")) out.insert(*indices);
      if (const auto targets = primitive.find("targets"); targets != primitive.end() && targets->is_array())
        for (const json& target : *targets) values(target);
    }
  });
  each("nodes", [&](const json& node) {
    const auto extensions = node.find("extensions");
    if (extensions == node.end() || !extensions->is_object()) return;
    const auto ext = extensions->find("EXT_mesh_gpu_instancing");
    if (ext != extensions->end() && ext->is_object())
      if (const auto attributes = ext->find("attributes"); attributes != ext->end()) values(*attributes);
  });
  each("skins", [&](const json& skin) {
    if (const auto ibm = indexAt(skin, "inverseBindMatrices")) out.insert(*ibm);
  });
  each("animations", [&](const json& animation) {
    const auto samplers = animation.find("samplers");
    if (samplers == animation.end() || !samplers->is_array()) return;
    for (const json& sampler : *samplers)
      if (sampler.is_object())
        for (const char* key : {"input", "output"})
          if (const auto a = indexAt(sampler, key)) out.insert(*a);
  });
  return out;
}

// EXT_mesh_gpu_instancing (the validator does not check it; its core rules for attributes, by analogy):
// "attributes" a non-empty object of accessor indices (UNDEFINED_PROPERTY, EMPTY_ENTITY,
// UNRESOLVED_REFERENCE); TRANSLATION and SCALE VEC3 float, ROTATION VEC4 float or normalised byte or
// short (EXT_MESH_GPU_INSTANCING_ATTRIBUTE_INVALID_FORMAT); every accessor the same count
// (EXT_MESH_GPU_INSTANCING_UNEQUAL_ACCESSOR_COUNT). Refused: the builder reads them as given. A name
// that is neither of the three nor starts with "_" (EXT_MESH_GPU_INSTANCING_INVALID_ATTRIBUTE) and a
// node without a mesh (EXT_MESH_GPU_INSTANCING_NODE_WITHOUT_MESH) change nothing drawn: warnings.
void checkInstancing(Checker& c, const std::vector<AccessorShape>& shapes) {
  c.forEach("nodes", [&](const json& node, const std::string& np, std::size_t) {
    const auto extensions = node.find("extensions");
    if (extensions == node.end() || !extensions->is_object()) return;
    const auto ext = extensions->find("EXT_mesh_gpu_instancing");
    if (ext == extensions->end() || !ext->is_object()) return;
    const std::string ep = at(at(np, "extensions"), "EXT_mesh_gpu_instancing");
    if (!node.contains("mesh"))
      c.warn("EXT_MESH_GPU_INSTANCING_NODE_WITHOUT_MESH", ep, "the node has no mesh to instance");
    const json* attributes = c.object(*ext, ep, "attributes", true);
    if (!attributes) return;
    const std::string ap = at(ep, "attributes");
    if (attributes->empty()) {
      c.refuse("EMPTY_ENTITY", ap, "attributes must name at least one accessor");
      return;
    }
    std::int64_t count = -1;
    for (auto it = attributes->begin(); it != attributes->end(); ++it) {
      const std::string p = at(ap, it.key());
      const auto accessor = c.indexValue(*it, p, "accessors");
      if (!accessor || !shapes[*accessor].valid) continue;
      const AccessorShape& shape = shapes[*accessor];
      if (count < 0)
        count = shape.count;
      else if (shape.count != count)
        c.refuse("EXT_MESH_GPU_INSTANCING_UNEQUAL_ACCESSOR_COUNT", p,
                 "accessors[" + std::to_string(*accessor) + "] has " + std::to_string(shape.count) +
                     " elements, another attribute " + std::to_string(count));
      const json* a = c.element("accessors", *accessor);
      const bool normalized = a && a->value("normalized", false);
      const std::string& name = it.key();
      const bool floats = shape.componentType == kFloat;
      std::string wanted;
      if ((name == "TRANSLATION" || name == "SCALE") && !(shape.components == 3 && floats))
        wanted = "VEC3 FLOAT";
      else if (name == "ROTATION" &&
               !(shape.components == 4 &&
                 (floats || ((shape.componentType == kByte || shape.componentType == kShort) && normalized))))
        wanted = "VEC4 FLOAT, normalized BYTE or normalized SHORT";
      if (!wanted.empty())
        c.refuse(
            "EXT_MESH_GPU_INSTANCING_ATTRIBUTE_INVALID_FORMAT", p,
            "accessors[" + std::to_string(*accessor) + "] has the wrong format for " + name + "; it must be " + wanted);
      if (name != "TRANSLATION" && name != "ROTATION" && name != "SCALE" && name.rfind('_', 0) != 0)
        c.warn(
            "EXT_MESH_GPU_INSTANCING_INVALID_ATTRIBUTE", p,
            "\"" + name + "\" is not TRANSLATION, ROTATION or SCALE, and a custom attribute's name starts with \"_\"");
    }
  });
}

// Every object's "name" is a string (the validator's TYPE_MISMATCH; quatview prints names, so it
// reads them). Reported, not refused: a name changes nothing drawn.
void checkNames(Checker& c) {
  const auto check = [&](const json& object, const std::string& p) {
    const auto name = object.find("name");
    if (name != object.end() && !name->is_string())
      c.tolerate("TYPE_MISMATCH", at(p, "name"), shown(*name) + " is not a string");
  };
  for (const char* array : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images", "materials",
                            "meshes", "nodes", "samplers", "scenes", "skins", "textures"})
    c.forEach(array, [&](const json& object, const std::string& p, std::size_t) { check(object, p); });
  const json& root = c.root();
  const auto extensions = root.find("extensions");
  if (extensions == root.end() || !extensions->is_object()) return;
  const auto lights = extensions->find("KHR_lights_punctual");
  if (lights == extensions->end() || !lights->is_object()) return;
  const auto list = lights->find("lights");
  if (list == lights->end() || !list->is_array()) return;
  for (std::size_t i = 0; i < list->size(); ++i)
    if ((*list)[i].is_object()) check((*list)[i], at("/extensions/KHR_lights_punctual/lights", i));
}

// KHR_lights_punctual's lights: the JSON types of what the builder reads (its values are checked there).
void checkLights(Checker& c) {
  const json& root = c.root();
  const auto extensions = root.find("extensions");
  if (extensions == root.end() || !extensions->is_object()) return;
  const auto punctual = extensions->find("KHR_lights_punctual");
  if (punctual == extensions->end() || !punctual->is_object()) return;
  const std::string lp = "/extensions/KHR_lights_punctual";
  const json* lights = c.array(*punctual, lp, "lights", true);
  if (!lights) return;
  for (std::size_t i = 0; i < lights->size(); ++i) {
    const std::string p = at(at(lp, "lights"), i);
    const json& light = (*lights)[i];
    if (!light.is_object()) {
      c.refuse("TYPE_MISMATCH", p, shown(light) + " is not an object");
      continue;
    }
    c.string(light, p, "type", true);
    c.numbers(light, p, "color", 3);
    c.number(light, p, "intensity");
    c.number(light, p, "range");
    if (const json* spot = c.object(light, p, "spot")) {
      c.number(*spot, at(p, "spot"), "innerConeAngle");
      c.number(*spot, at(p, "spot"), "outerConeAngle");
    }
  }
}

// KHR_materials_variants: the root's named variants and each primitive's mappings (a material and the
// variants it is drawn in; a variant mapped twice in one primitive is ambiguous).
void checkMaterialVariants(Checker& c) {
  const json& root = c.root();
  std::size_t variantCount = 0;
  if (const auto extensions = root.find("extensions"); extensions != root.end() && extensions->is_object())
    if (const auto ext = extensions->find("KHR_materials_variants"); ext != extensions->end() && ext->is_object()) {
      const std::string vp = "/extensions/KHR_materials_variants";
      if (const json* variants = c.array(*ext, vp, "variants", true)) {
        variantCount = variants->size();
        for (std::size_t i = 0; i < variants->size(); ++i) {
          if ((*variants)[i].is_object())
            c.string((*variants)[i], at(at(vp, "variants"), i), "name", true);
          else
            c.refuse("TYPE_MISMATCH", at(at(vp, "variants"), i), shown((*variants)[i]) + " is not an object");
        }
      }
    }
  c.forEach("meshes", [&](const json& mesh, const std::string& mp, std::size_t) {
    const json* primitives = c.array(mesh, mp, "primitives");
    for (std::size_t k = 0; primitives && k < primitives->size(); ++k) {
      const json& primitive = (*primitives)[k];
      const auto extensions = primitive.is_object() ? primitive.find("extensions") : primitive.end();
      if (!primitive.is_object() || extensions == primitive.end() || !extensions->is_object()) continue;
      const auto ext = extensions->find("KHR_materials_variants");
      if (ext == extensions->end() || !ext->is_object()) continue;
      const std::string ep = at(at(at(at(mp, "primitives"), k), "extensions"), "KHR_materials_variants");
      const json* mappings = c.array(*ext, ep, "mappings", true);
      std::vector<bool> mapped(variantCount, false);
      for (std::size_t m = 0; mappings && m < mappings->size(); ++m) {
        const std::string p = at(at(ep, "mappings"), m);
        const json& mapping = (*mappings)[m];
        if (!mapping.is_object()) {
          c.refuse("TYPE_MISMATCH", p, shown(mapping) + " is not an object");
          continue;
        }
        c.index(mapping, p, "material", "materials", true);
        const json* variants = c.array(mapping, p, "variants", true);
        for (std::size_t v = 0; variants && v < variants->size(); ++v) {
          const json& index = (*variants)[v];
          const std::string vp = at(at(p, "variants"), v);
          if (!isInteger(index) || asInt64(index) < 0) {
            c.refuse("INVALID_INDEX", vp, shown(index) + " is not a valid index (a non-negative integer)");
          } else if (static_cast<std::uint64_t>(asInt64(index)) >= variantCount) {
            c.refuse("UNRESOLVED_REFERENCE", vp,
                     "refers to variant " + shown(index) + ", but the file has " + std::to_string(variantCount));
          } else if (mapped[static_cast<std::size_t>(asInt64(index))]) {
            c.refuse("KHR_MATERIALS_VARIANTS_NON_UNIQUE_VARIANT", vp,
                     "variant " + shown(index) + " is mapped twice in this primitive");
          } else {
            mapped[static_cast<std::size_t>(asInt64(index))] = true;
          }
        }
      }
    }
  });
}

// Extensions whose objects quatview (or the validator) reads: the ones it draws, and KHR_texture_basisu.
bool isReadExtension(const std::string& name) { return isDrawnExtension(name) || name == "KHR_texture_basisu"; }

// Every "extensions" member is an object, and so is each extension quatview reads inside it
// (TYPE_MISMATCH, as the validator reports it). Refused for the decoded extensions, whose data is then
// missing; the others are drawn without the extension. "extras" are never looked into.
void checkExtensionTypes(Checker& c, const json& value, const std::string& pointer) {
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) checkExtensionTypes(c, value[i], at(pointer, i));
    return;
  }
  if (!value.is_object()) return;
  for (auto it = value.begin(); it != value.end(); ++it) {
    if (it.key() == "extras") continue;
    const std::string p = at(pointer, it.key());
    if (it.key() != "extensions") {
      checkExtensionTypes(c, *it, p);
      continue;
    }
    if (!it->is_object()) {
      c.tolerate("TYPE_MISMATCH", p, shown(*it) + " is not an object");
      continue;
    }
    for (auto e = it->begin(); e != it->end(); ++e) {
      if (!isReadExtension(e.key())) continue;
      if (!e->is_object()) {
        const std::string message = shown(*e) + " is not an object";
        if (isDecodedExtension(e.key()))
          c.refuse("TYPE_MISMATCH", at(p, e.key()), message);
        else
          c.tolerate("TYPE_MISMATCH", at(p, e.key()), message);
        continue;
      }
      checkExtensionTypes(c, *e, at(p, e.key()));
    }
  }
}

// The texture bindings of a material: each textureInfo's pointer and the TEXCOORD set it reads
// (KHR_texture_transform's texCoord replaces the info's own).
std::vector<std::pair<std::string, std::int64_t>> textureBindings(const json& material, const std::string& p) {
  std::vector<std::pair<std::string, std::int64_t>> bindings;
  const auto add = [&](const json& owner, const std::string& op, const char* key) {
    const auto info = owner.find(key);
    if (info == owner.end() || !info->is_object() || !info->contains("index")) return;
    std::string where = at(op, key);
    const auto set = info->find("texCoord");
    std::int64_t texCoord = set != info->end() && isInteger(*set) ? asInt64(*set) : 0;
    if (const auto ext = info->find("extensions"); ext != info->end() && ext->is_object())
      if (const auto t = ext->find("KHR_texture_transform"); t != ext->end() && t->is_object())
        if (const auto tc = t->find("texCoord"); tc != t->end() && isInteger(*tc)) {
          texCoord = asInt64(*tc);
          where = at(at(where, "extensions"), "KHR_texture_transform");
        }
    bindings.emplace_back(where, texCoord);
  };
  if (const auto pbr = material.find("pbrMetallicRoughness"); pbr != material.end() && pbr->is_object()) {
    add(*pbr, at(p, "pbrMetallicRoughness"), "baseColorTexture");
    add(*pbr, at(p, "pbrMetallicRoughness"), "metallicRoughnessTexture");
  }
  for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) add(material, p, key);
  if (const auto extensions = material.find("extensions"); extensions != material.end() && extensions->is_object())
    for (const ExtensionProperty& property : kExtensionProperties)
      if (property.shape == Shape::Texture || property.shape == Shape::NormalTexture)
        if (const auto ext = extensions->find(property.extension); ext != extensions->end() && ext->is_object())
          add(*ext, at(at(p, "extensions"), property.extension), property.key);
  return bindings;
}

// Every texture a primitive's material binds needs the TEXCOORD set it reads
// (MESH_PRIMITIVE_TOO_FEW_TEXCOORDS). Reported, not refused: the primitive is drawn all the same.
void checkTexCoords(Checker& c) {
  forEachPrimitive(c, [&](const json& prim, const json& attributes, const std::string& pp) {
    const auto material = indexAt(prim, "material");
    const json* m = material ? c.element("materials", *material) : nullptr;
    if (!m || !m->is_object()) return;
    for (const auto& [where, texCoord] : textureBindings(*m, at("/materials", *material)))
      if (!attributes.contains("TEXCOORD_" + std::to_string(texCoord)))
        c.tolerate("MESH_PRIMITIVE_TOO_FEW_TEXCOORDS", at(pp, "material"),
                   "the texture binding " + where + " needs a TEXCOORD_" + std::to_string(texCoord) + " attribute");
  });
}

// A material's textures that are read in tangent space, and whether it has the core normal texture that
// tells how to generate one.
struct TangentSpaceNeed {
  bool needed = false;
  bool normalTexture = false;
};
TangentSpaceNeed tangentSpaceNeed(const json& material) {
  TangentSpaceNeed need;
  need.normalTexture = material.contains("normalTexture");
  need.needed = need.normalTexture;
  const auto extensions = material.find("extensions");
  if (extensions == material.end() || !extensions->is_object()) return need;
  for (const auto& [extension, texture] : {std::pair{"KHR_materials_clearcoat", "clearcoatNormalTexture"},
                                           std::pair{"KHR_materials_anisotropy", "anisotropyTexture"}})
    if (const auto ext = extensions->find(extension); ext != extensions->end() && ext->is_object())
      need.needed = need.needed || ext->contains(texture);
  return need;
}

// Whether `count` vertices (or indices) make whole shapes of `mode` (MESH_PRIMITIVE_INCOMPATIBLE_MODE).
bool countFitsMode(std::int64_t count, std::int64_t mode) {
  switch (mode) {
    case 1: return count >= 2 && count % 2 == 0;  // LINES
    case 2:                                       // LINE_LOOP
    case 3: return count >= 2;                    // LINE_STRIP
    case 4: return count >= 3 && count % 3 == 0;  // TRIANGLES
    case 5:                                       // TRIANGLE_STRIP
    case 6: return count >= 3;                    // TRIANGLE_FAN
    default: return count >= 1;                   // POINTS
  }
}

// A primitive's attribute names and formats against glTF's table (gltf_attribute_formats.h) and the
// rules between its attributes, as the validator checks them. An invalid format of an attribute
// quatview draws is refused (the builder reads streams by the same table); of one it does not draw,
// reported. The other rules change nothing drawn: reported.
void checkPrimitiveAttributes(Checker& c, const std::vector<AccessorShape>& shapes) {
  const bool quantized = usesExtension(c.root(), "KHR_mesh_quantization");
  const auto shapeOf = [&](const json& index) -> const AccessorShape* {
    if (!isInteger(index) || asInt64(index) < 0 || static_cast<std::size_t>(asInt64(index)) >= shapes.size())
      return nullptr;
    const AccessorShape& shape = shapes[static_cast<std::size_t>(asInt64(index))];
    return shape.valid ? &shape : nullptr;
  };
  const auto checkFormat = [&](const SemanticName& name, AttributePlace place, const json& index,
                               const std::string& p) {
    const AccessorShape* shape = shapeOf(index);
    if (!shape || shape->componentType == kUnsignedInt) return;  // UNSIGNED_INT has its own code
    const AttributeFormat format{shape->vector ? shape->components : 0,
                                 static_cast<ComponentType>(shape->componentType), shape->normalized};
    if (isAllowedFormat(format, name.semantic, place, quantized)) return;
    std::string allowed;
    for (const AttributeFormat& a : allowedFormats(name.semantic, place, quantized))
      allowed += (allowed.empty() ? "" : ", ") + formatText(a);
    const std::string message = "accessors[" + std::to_string(asInt64(index)) + "] is " +
                                (shape->vector ? formatText(format) : "not a vector") + "; " +
                                std::string(name.semantic) + " must be one of " + allowed;
    if (isDrawnAttribute(name, place))
      c.refuse("MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT", p, message);
    else
      c.tolerate("MESH_PRIMITIVE_ATTRIBUTES_ACCESSOR_INVALID_FORMAT", p, message);
  };
  forEachPrimitive(c, [&](const json& prim, const json& attributes, const std::string& pp) {
    const std::string ap = at(pp, "attributes");
    std::map<std::string_view, std::set<int>> sets;
    for (auto it = attributes.begin(); it != attributes.end(); ++it) {
      const std::string p = at(ap, it.key());
      if (it.key().rfind('_', 0) == 0) continue;  // an application's own attribute
      const auto name = semanticName(it.key(), AttributePlace::Primitive);
      if (!name) {
        c.tolerate("MESH_PRIMITIVE_INVALID_ATTRIBUTE", p, "\"" + it.key() + "\" is not a glTF attribute semantic");
        continue;
      }
      if (name->indexed) sets[name->semantic].insert(name->set);
      checkFormat(*name, AttributePlace::Primitive, *it, p);
    }
    for (const auto& [semantic, indexSets] : sets)
      if (*indexSets.rbegin() + 1 != static_cast<int>(indexSets.size()))
        c.tolerate("MESH_PRIMITIVE_INDEXED_SEMANTIC_CONTINUITY", ap,
                   "the sets of " + std::string(semantic) + " are not numbered 0, 1, ... without a gap");
    if (sets["JOINTS"].size() != sets["WEIGHTS"].size())
      c.tolerate("MESH_PRIMITIVE_JOINTS_WEIGHTS_MISMATCH", ap,
                 std::to_string(sets["JOINTS"].size()) + " JOINTS_n sets but " +
                     std::to_string(sets["WEIGHTS"].size()) + " WEIGHTS_n sets");
    if (attributes.contains("TANGENT") && !attributes.contains("NORMAL"))
      c.warn("MESH_PRIMITIVE_TANGENT_WITHOUT_NORMAL", at(ap, "TANGENT"), "TANGENT is defined without NORMAL");
    if (const auto targets = prim.find("targets"); targets != prim.end() && targets->is_array())
      for (std::size_t t = 0; t < targets->size(); ++t) {
        const json& target = (*targets)[t];
        if (!target.is_object()) continue;
        for (auto it = target.begin(); it != target.end(); ++it) {
          const std::string p = at(at(at(pp, "targets"), t), it.key());
          if (!attributes.contains(it.key()))
            c.tolerate("MESH_PRIMITIVE_MORPH_TARGET_NO_BASE_ACCESSOR", p,
                       "the primitive has no " + it.key() + " attribute for this target to move");
          if (it.key().rfind('_', 0) == 0) continue;
          const auto name = semanticName(it.key(), AttributePlace::MorphTarget);
          if (!name) {
            c.tolerate("MESH_PRIMITIVE_INVALID_ATTRIBUTE", p,
                       "\"" + it.key() + "\" is not an attribute semantic a morph target can have");
            continue;
          }
          checkFormat(*name, AttributePlace::MorphTarget, *it, p);
        }
      }
    if (!attributes.contains("TANGENT"))
      if (const auto material = indexAt(prim, "material"))
        if (const json* m = c.element("materials", *material); m && m->is_object()) {
          // With a normal texture the tangents are generated from its UVs (glTF 3.7.2.1); the validator's
          // warning for that (MESH_PRIMITIVE_GENERATED_TANGENT_SPACE) is not given: it would be printed on
          // every render of most normal-mapped assets, and --strict would refuse them.
          const TangentSpaceNeed need = tangentSpaceNeed(*m);
          if (need.needed && !need.normalTexture)
            c.tolerate("MESH_PRIMITIVE_NO_TANGENT_SPACE", at(pp, "material"),
                       "the material reads a texture in tangent space, but the primitive has no TANGENT and the "
                       "material no normal texture to generate one by");
        }
    const auto mode = prim.find("mode");
    const std::int64_t drawMode = mode != prim.end() && isInteger(*mode) ? asInt64(*mode) : 4;
    const auto indices = prim.find("indices");
    const auto position = attributes.find("POSITION");
    const AccessorShape* counted = indices != prim.end()          ? shapeOf(*indices)
                                   : position != attributes.end() ? shapeOf(*position)
                                                                  : nullptr;
    if (counted && !countFitsMode(counted->count, drawMode))
      c.warn("MESH_PRIMITIVE_INCOMPATIBLE_MODE", pp,
             std::to_string(counted->count) + (indices != prim.end() ? " indices" : " vertices") +
                 " do not make whole shapes of mode " + std::to_string(drawMode));
  });
}

// A node's skin and weights against its mesh (NODE_SKIN_WITH_NON_SKINNED_MESH, NODE_WEIGHTS_INVALID),
// and a skinned node's joints in the scenes that draw it (NODE_SKIN_NO_SCENE). Reported, not refused:
// the mesh is drawn by the node's matrix, with the weights it has, by joints posed outside the scene.
void checkSkinnedNodes(Checker& c) {
  const auto primitivesOf = [&](const json& node) -> const json* {
    const auto mesh = indexAt(node, "mesh");
    const json* m = mesh ? c.element("meshes", *mesh) : nullptr;
    const auto primitives = m ? m->find("primitives") : json::const_iterator();
    return m && primitives != m->end() && primitives->is_array() ? &*primitives : nullptr;
  };
  c.forEach("nodes", [&](const json& node, const std::string& p, std::size_t) {
    const json* primitives = primitivesOf(node);
    if (!primitives) return;
    const bool jointsData = std::any_of(primitives->begin(), primitives->end(), [](const json& primitive) {
      const auto attributes = primitive.is_object() ? primitive.find("attributes") : json::const_iterator();
      return primitive.is_object() && attributes != primitive.end() && attributes->is_object() &&
             attributes->contains("JOINTS_0") && attributes->contains("WEIGHTS_0");
    });
    if (const auto skin = indexAt(node, "skin"); skin && c.element("skins", *skin)) {
      if (!jointsData)
        c.tolerate("NODE_SKIN_WITH_NON_SKINNED_MESH", p,
                   "the node has skin " + std::to_string(*skin) + ", but its mesh has no JOINTS_0 and WEIGHTS_0");
    } else if (jointsData && !node.contains("skin")) {
      c.warn("NODE_SKINNED_MESH_WITHOUT_SKIN", p,
             "the node's mesh has JOINTS_0 and WEIGHTS_0, but the node has no skin");
    }
    const auto weights = node.find("weights");
    if (weights == node.end() || !weights->is_array() || primitives->empty() || !(*primitives)[0].is_object()) return;
    const auto targets = (*primitives)[0].find("targets");
    const std::size_t count = targets != (*primitives)[0].end() && targets->is_array() ? targets->size() : 0;
    if (weights->size() != count)
      c.tolerate("NODE_WEIGHTS_INVALID", at(p, "weights"),
                 "has " + std::to_string(weights->size()) + " weights; the mesh has " + std::to_string(count) +
                     " morph targets");
  });
  c.forEach("scenes", [&](const json& scene, const std::string&, std::size_t) {
    // The scene's nodes: its roots and their descendants (each once, so a loop ends).
    std::set<std::size_t> inScene;
    std::vector<std::size_t> open;
    if (const auto roots = scene.find("nodes"); roots != scene.end() && roots->is_array())
      for (const json& r : *roots)
        if (isInteger(r) && asInt64(r) >= 0) open.push_back(static_cast<std::size_t>(asInt64(r)));
    while (!open.empty()) {
      const std::size_t n = open.back();
      open.pop_back();
      const json* node = c.element("nodes", n);
      if (!node || !inScene.insert(n).second) continue;
      if (const auto children = node->find("children"); children != node->end() && children->is_array())
        for (const json& child : *children)
          if (isInteger(child) && asInt64(child) >= 0) open.push_back(static_cast<std::size_t>(asInt64(child)));
    }
    for (const std::size_t n : inScene) {
      const json& node = *c.element("nodes", n);
      const auto skin = indexAt(node, "skin");
      const json* s = skin ? c.element("skins", *skin) : nullptr;
      const auto joints = s ? s->find("joints") : json::const_iterator();
      if (!s || !node.contains("mesh") || joints == s->end() || !joints->is_array()) continue;
      const bool allIn = std::all_of(joints->begin(), joints->end(), [&](const json& j) {
        return !isInteger(j) || asInt64(j) < 0 || inScene.count(static_cast<std::size_t>(asInt64(j)));
      });
      if (!allIn)
        c.tolerate("NODE_SKIN_NO_SCENE", at("/nodes", n),
                   "the skinned node is in a scene that does not hold every joint of skin " + std::to_string(*skin));
    }
  });
}

}  // namespace

std::size_t componentSize(std::int64_t type) {
  switch (type) {
    case kByte:
    case kUnsignedByte: return 1;
    case kShort:
    case kUnsignedShort: return 2;
    case kUnsignedInt:
    case kFloat: return 4;
    default: return 0;
  }
}

std::size_t componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  return 0;
}

CheckedFacts checkDocument(const json& root, bool binary, bool hasBinChunk, std::vector<Issue>& issues) {
  Checker c(root, issues);
  bool supported = true;
  checkAsset(c, supported);
  if (!supported) return {};  // another format: its other properties mean something else
  if (looksLikeGltf1(root)) {
    c.refuse("UNKNOWN_ASSET_MAJOR_VERSION", "",
             "this is a glTF 1.0 file (its collections are objects, not arrays); quatview reads glTF 2.0 only");
    return {};
  }
  for (const char* name :
       {"accessors", "animations", "buffers", "bufferViews", "cameras", "extensionsRequired", "extensionsUsed",
        "images", "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
    const json* a = c.array(root, "", name);
    if (a && a->empty()) c.tolerate("EMPTY_ENTITY", at("", name), std::string(name) + " is an empty array");
  }
  checkExtensions(c);
  checkBuffers(c, binary, hasBinChunk);
  checkBufferViews(c);
  std::vector<AccessorShape> shapes;
  checkAccessors(c, referencedAccessors(root), shapes);
  checkMeshes(c, shapes);
  checkInstancing(c, shapes);
  checkNodes(c);
  checkSkinnedNodes(c);
  checkTexCoords(c);
  checkPrimitiveAttributes(c, shapes);
  checkNames(c);
  checkLights(c);
  checkMaterialVariants(c);
  checkExtensionTypes(c, root, "");
  checkMaterials(c);
  checkTexturesImagesSamplers(c);
  checkCamerasSkinsAnimations(c);
  return std::move(c.facts());
}

namespace {

// The image format its first bytes show: "image/png", "image/jpeg", ... or "" when not recognised.
std::string sniffImage(const Bytes& b) {
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return "image/png";
  if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
  if (b.size() >= 12 && std::memcmp(b.data(), "RIFF", 4) == 0 && std::memcmp(b.data() + 8, "WEBP", 4) == 0)
    return "image/webp";
  if (b.size() >= 12 && std::memcmp(b.data() + 4, "ftypavif", 8) == 0) return "image/avif";
  if (b.size() >= 12 && std::memcmp(b.data(), "\xABKTX 20\xBB", 8) == 0) return "image/ktx2";
  return "";
}

std::uint32_t readIndex(const unsigned char* p, std::int64_t type) {
  switch (type) {
    case kUnsignedByte: return *p;
    case kUnsignedShort: return static_cast<std::uint32_t>(p[0] | p[1] << 8);
    default:
      return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
             static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  }
}

// Calls each(element, component, value) for every component of `count` elements `step` bytes apart;
// the component type is chosen once, outside the loop, so each call inlines (this walks every vertex).
template <typename Each>
void visitComponents(const unsigned char* data, std::int64_t count, std::int64_t step, std::size_t components,
                     std::int64_t type, Each&& each) {
  const auto loop = [&](std::size_t size, auto read) {
    for (std::int64_t e = 0; e < count; ++e) {
      const unsigned char* element = data + e * step;
      for (std::size_t k = 0; k < components; ++k) each(e, k, static_cast<double>(read(element + k * size)));
    }
  };
  switch (type) {
    case kByte: loop(1, [](const unsigned char* q) { return static_cast<signed char>(*q); }); break;
    case kUnsignedByte: loop(1, [](const unsigned char* q) { return *q; }); break;
    case kShort: loop(2, [](const unsigned char* q) { return static_cast<std::int16_t>(q[0] | q[1] << 8); }); break;
    case kUnsignedShort: loop(2, [](const unsigned char* q) { return q[0] | q[1] << 8; }); break;
    case kUnsignedInt: loop(4, [](const unsigned char* q) { return readIndex(q, kUnsignedInt); }); break;
    default:
      loop(4, [](const unsigned char* q) {
        float f;
        std::memcpy(&f, q, 4);
        return f;
      });
  }
}

// Whether every float of `count` elements of `components` floats, `step` bytes apart, is finite: the
// exponent bits alone, in a loop the compiler keeps tight (the per-value walk costs several times more).
bool allFloatsFinite(const unsigned char* data, std::int64_t count, std::int64_t step, std::size_t components) {
  std::uint32_t notFinite = 0;
  for (std::int64_t e = 0; e < count; ++e) {
    const unsigned char* element = data + e * step;
    for (std::size_t k = 0; k < components; ++k) {
      std::uint32_t bits;
      std::memcpy(&bits, element + k * 4, 4);
      notFinite |= static_cast<std::uint32_t>((bits & 0x7f800000u) == 0x7f800000u);
    }
  }
  return notFinite == 0;
}

// The largest of `count` unsigned integers of type `type` (an index accessor), `step` bytes apart.
std::uint32_t largestIndex(const unsigned char* data, std::int64_t count, std::int64_t step, std::int64_t type) {
  const auto largestOf = [&](auto zero) {  // the type chosen once, outside the loop (it vectorises)
    decltype(zero) largest = 0;
    if (step == sizeof largest) {  // packed, as index buffers are: a plain loop
      for (std::int64_t e = 0; e < count; ++e) {
        decltype(zero) value;
        std::memcpy(&value, data + e * sizeof value, sizeof value);
        largest = std::max(largest, value);
      }
      return static_cast<std::uint32_t>(largest);
    }
    for (std::int64_t e = 0; e < count; ++e) {
      decltype(zero) value;
      std::memcpy(&value, data + e * step, sizeof value);  // glTF is little-endian, as this machine
      largest = std::max(largest, value);
    }
    return static_cast<std::uint32_t>(largest);
  };
  if (type == kUnsignedByte) return largestOf(std::uint8_t{});
  if (type == kUnsignedShort) return largestOf(std::uint16_t{});
  return largestOf(std::uint32_t{});
}

}  // namespace

namespace {

// JOINTS_n/WEIGHTS_n of every primitive a skinned node draws, as the validator checks them: per vertex,
// every set's joint below the skin's joint count (ACCESSOR_JOINTS_INDEX_OOB, refused: the draw would
// read another skin's matrices), no joint twice with a non-zero weight (_DUPLICATE), no negative weight
// (ACCESSOR_WEIGHTS_NEGATIVE) and the weights of the joints counted summing to 1 within 2e-7 each, in
// float (_NON_NORMALIZED); a joint other than 0 with weight 0 is a warning. One issue per code and
// attribute, naming the first vertex. `readComponents(accessor, raw, each)` is checkData's reader.
template <typename ReadComponents>
void checkJointsAndWeights(Checker& c, ReadComponents&& readComponents) {
  std::set<std::pair<std::size_t, std::size_t>> checked;  // (mesh, joint count)
  c.forEach("nodes", [&](const json& node, const std::string&, std::size_t) {
    const auto mesh = indexAt(node, "mesh"), skin = indexAt(node, "skin");
    const json* m = mesh ? c.element("meshes", *mesh) : nullptr;
    const json* s = skin ? c.element("skins", *skin) : nullptr;
    const auto jointList = s ? s->find("joints") : json::const_iterator();
    if (!m || !s || jointList == s->end() || !jointList->is_array()) return;
    const std::size_t jointCount = jointList->size();
    const auto primitives = m->find("primitives");
    if (primitives == m->end() || !primitives->is_array() || !checked.insert({*mesh, jointCount}).second) return;
    for (std::size_t k = 0; k < primitives->size(); ++k) {
      const json& prim = (*primitives)[k];
      const auto attributes = prim.is_object() ? prim.find("attributes") : json::const_iterator();
      if (!prim.is_object() || attributes == prim.end() || !attributes->is_object()) continue;
      const std::string ap = at(at(at(at("/meshes", *mesh), "primitives"), k), "attributes");
      // Each set's values, vertex-major (4 per vertex), weights mapped to 0-1 when normalized.
      std::vector<std::vector<double>> joints, weights;
      std::int64_t vertices = -1;
      for (std::size_t set = 0;; ++set) {
        const auto j = indexAt(*attributes, ("JOINTS_" + std::to_string(set)).c_str());
        const auto w = indexAt(*attributes, ("WEIGHTS_" + std::to_string(set)).c_str());
        const json* ja = j ? c.element("accessors", *j) : nullptr;
        const json* wa = w ? c.element("accessors", *w) : nullptr;
        const auto vec4 = [](const json* a) { return a && a->contains("type") && (*a)["type"] == "VEC4"; };
        if (!vec4(ja) || !vec4(wa)) break;
        const auto read = [&](const json& a, std::vector<double>& out) {
          const auto type = a.find("componentType");
          const bool normalized = a.contains("normalized") && a["normalized"] == true && type != a.end();
          const double scale = !normalized               ? 1.0
                               : *type == kUnsignedByte  ? 1.0 / 255
                               : *type == kUnsignedShort ? 1.0 / 65535
                                                         : 1.0;
          return readComponents(a, true, [&](std::int64_t, std::size_t, double v) { out.push_back(v * scale); });
        };
        std::vector<double> jv, wv;
        if (!read(*ja, jv) || !read(*wa, wv) || jv.size() != wv.size()) break;
        if (vertices >= 0 && static_cast<std::int64_t>(jv.size() / 4) != vertices) break;
        vertices = static_cast<std::int64_t>(jv.size() / 4);
        joints.push_back(std::move(jv));
        weights.push_back(std::move(wv));
      }
      std::map<std::string, std::pair<std::int64_t, std::int64_t>> found;  // code + set -> (first vertex, count)
      const auto note = [&](const char* code, std::size_t set, std::int64_t vertex) {
        auto& entry = found.emplace(std::string(code) + " " + std::to_string(set), std::pair{vertex, 0}).first->second;
        ++entry.second;
      };
      for (std::int64_t v = 0; v < vertices; ++v) {
        std::set<double> used;
        float sum = 0;
        double tolerance = 0;
        for (std::size_t component = 0; component < 4; ++component)
          for (std::size_t set = 0; set < joints.size(); ++set) {
            const double joint = joints[set][v * 4 + component], weight = weights[set][v * 4 + component];
            if (joint >= static_cast<double>(jointCount)) {
              note("ACCESSOR_JOINTS_INDEX_OOB", set, v);
              continue;
            }
            if (weight == 0) {
              if (joint != 0) note("ACCESSOR_JOINTS_USED_ZERO_WEIGHT", set, v);
              continue;
            }
            const bool first = used.insert(joint).second;
            if (!first) note("ACCESSOR_JOINTS_INDEX_DUPLICATE", set, v);
            if (weight < 0) {
              note("ACCESSOR_WEIGHTS_NEGATIVE", set, v);
            } else if (first) {
              sum += static_cast<float>(weight);
              tolerance += 2e-7;
            }
          }
        if (std::abs(static_cast<double>(sum) - 1.0) > tolerance)
          for (std::size_t set = 0; set < joints.size(); ++set) note("ACCESSOR_WEIGHTS_NON_NORMALIZED", set, v);
      }
      for (const auto& [key, where] : found) {
        const std::string code = key.substr(0, key.find(' '));
        const std::string set = key.substr(key.find(' ') + 1);
        const bool joint = code.rfind("ACCESSOR_JOINTS", 0) == 0;
        const std::string pointer = at(ap, (joint ? "JOINTS_" : "WEIGHTS_") + set);
        const std::string what = code == "ACCESSOR_JOINTS_INDEX_OOB"
                                     ? "a joint index not below the skin's " + std::to_string(jointCount) + " joints"
                                 : code == "ACCESSOR_JOINTS_INDEX_DUPLICATE"  ? "a joint used twice"
                                 : code == "ACCESSOR_JOINTS_USED_ZERO_WEIGHT" ? "a joint other than 0 with weight 0"
                                 : code == "ACCESSOR_WEIGHTS_NEGATIVE"        ? "a negative weight"
                                                                              : "weights that do not sum to 1";
        const std::string message =
            std::to_string(where.second) + " vertices (the first: " + std::to_string(where.first) + ") have " + what;
        if (code == "ACCESSOR_JOINTS_INDEX_OOB")
          c.refuse(code, pointer, message);
        else if (code == "ACCESSOR_JOINTS_USED_ZERO_WEIGHT")
          c.warn(code, pointer, message);
        else
          c.tolerate(code, pointer, message);
      }
    }
  });
}

}  // namespace

void checkData(const json& root, const std::vector<std::optional<Bytes>>& buffers,
               const std::vector<std::optional<Bytes>>& images, std::vector<Issue>& issues) {
  Checker c(root, issues);
  c.forEach("buffers", [&](const json& b, const std::string& p, std::size_t i) {
    const auto length = b.find("byteLength");
    if (i >= buffers.size() || !buffers[i] || length == b.end() || !isInteger(*length)) return;
    const auto declared = static_cast<std::uint64_t>(asInt64(*length));
    if (buffers[i]->size() < declared)
      c.refuse(
          "BUFFER_BYTE_LENGTH_MISMATCH", at(p, "byteLength"),
          "the data has " + std::to_string(buffers[i]->size()) + " bytes, less than the declared " + shown(*length));
    else if (buffers[i]->size() > declared + 3 && !b.contains("uri"))
      c.warn("BUFFER_GLB_CHUNK_TOO_BIG", p,
             "the BIN chunk has " + std::to_string(buffers[i]->size() - declared) + " bytes more than byteLength");
  });
  // The bytes of bufferViews[v], if it lies inside data that was read.
  const auto viewBytes = [&](std::size_t v, std::size_t& size) -> const unsigned char* {
    const json* view = c.element("bufferViews", v);
    if (!view) return nullptr;
    const auto b = view->find("buffer"), o = view->find("byteOffset"), l = view->find("byteLength");
    if (b == view->end() || !isInteger(*b) || l == view->end() || !isInteger(*l)) return nullptr;
    const auto bi = static_cast<std::size_t>(asInt64(*b));
    const std::int64_t offset = o != view->end() && isInteger(*o) ? asInt64(*o) : 0, length = asInt64(*l);
    if (bi >= buffers.size() || !buffers[bi] || offset < 0 || length < 0 ||
        static_cast<std::uint64_t>(offset) + static_cast<std::uint64_t>(length) > buffers[bi]->size())
      return nullptr;
    size = static_cast<std::size_t>(length);
    return buffers[bi]->data() + offset;
  };
  c.forEach("accessors", [&](const json& a, const std::string& p, std::size_t) {
    const auto sparse = a.find("sparse");
    const auto countIt = a.find("count");
    if (sparse == a.end() || !sparse->is_object() || countIt == a.end() || !isInteger(*countIt)) return;
    const auto n = sparse->find("count");
    const auto indices = sparse->find("indices");
    if (n == sparse->end() || !isInteger(*n) || indices == sparse->end() || !indices->is_object()) return;
    const auto bv = indices->find("bufferView"), ct = indices->find("componentType"), bo = indices->find("byteOffset");
    if (bv == indices->end() || !isInteger(*bv) || ct == indices->end() || !isInteger(*ct)) return;
    const std::int64_t type = asInt64(*ct);
    const std::size_t size = componentSize(type);
    if (size == 0 || (size == 4 && type != kUnsignedInt)) return;
    std::size_t viewSize = 0;
    const unsigned char* data = viewBytes(static_cast<std::size_t>(asInt64(*bv)), viewSize);
    const std::int64_t offset = bo != indices->end() && isInteger(*bo) ? asInt64(*bo) : 0;
    const std::int64_t count = asInt64(*n);
    if (!data || offset < 0 || count < 1 ||
        static_cast<std::uint64_t>(offset) + static_cast<std::uint64_t>(count) * size > viewSize)
      return;  // the structural checks report what does not fit
    const std::int64_t elements = asInt64(*countIt);
    const std::string ip = at(at(p, "sparse"), "indices");
    std::int64_t previous = -1;
    for (std::int64_t i = 0; i < count; ++i) {
      const std::int64_t value = readIndex(data + offset + i * static_cast<std::int64_t>(size), type);
      if (value <= previous) {
        c.refuse("ACCESSOR_SPARSE_INDICES_NON_INCREASING", ip,
                 "element " + std::to_string(i) + " (" + std::to_string(value) +
                     ") is not greater than the previous (" + std::to_string(previous) + ")");
        return;
      }
      if (value >= elements) {
        c.refuse("ACCESSOR_SPARSE_INDEX_OOB", ip,
                 "element " + std::to_string(i) + " (" + std::to_string(value) +
                     ") is not less than the accessor's count " + std::to_string(elements));
        return;
      }
      previous = value;
    }
  });
  // Visits the value of every component of a plain (not sparse; with `raw`, normalized too, its integers
  // unmapped) accessor that lies inside its data: each(element, component, value). False when it cannot
  // be read.
  struct Stored {
    const unsigned char* data;
    std::int64_t count, step, type;
    std::size_t components;
  };
  const auto storedLayout = [&](const json& a, bool raw) -> std::optional<Stored> {
    const auto bv = a.find("bufferView"), ct = a.find("componentType"), n = a.find("count"), t = a.find("type");
    if (bv == a.end() || !isInteger(*bv) || ct == a.end() || !isInteger(*ct) || n == a.end() || !isInteger(*n) ||
        t == a.end() || !t->is_string() || a.contains("sparse") ||
        (!raw && a.contains("normalized") && a["normalized"] != false))
      return std::nullopt;
    const std::int64_t type = asInt64(*ct), count = asInt64(*n);
    const std::size_t size = componentSize(type), components = componentCount(t->get<std::string>());
    const json* view = c.element("bufferViews", static_cast<std::size_t>(asInt64(*bv)));
    if (!size || !components || !view || count < 1) return std::nullopt;
    const auto bs = view->find("byteStride");
    std::int64_t stride = bs != view->end() && isInteger(*bs) ? asInt64(*bs) : 0;
    if (stride % 4 != 0 || stride > 252) stride = 0;  // an invalid byteStride (refused above) reads as packed
    const auto bo = a.find("byteOffset");
    const std::int64_t offset = bo != a.end() && isInteger(*bo) ? asInt64(*bo) : 0;
    const auto elementSize = static_cast<std::int64_t>(size * components);
    const std::int64_t step = stride > 0 ? stride : elementSize;
    std::size_t viewSize = 0;
    const unsigned char* data = viewBytes(static_cast<std::size_t>(asInt64(*bv)), viewSize);
    if (!data || offset < 0 || offset + (count - 1) * step + elementSize > static_cast<std::int64_t>(viewSize))
      return std::nullopt;
    return Stored{data + offset, count, step, type, components};
  };
  const auto eachStoredComponent = [&](const json& a, bool raw, auto&& each) {
    const std::optional<Stored> stored = storedLayout(a, raw);
    if (stored) visitComponents(stored->data, stored->count, stored->step, stored->components, stored->type, each);
    return stored.has_value();
  };
  const auto eachComponent = [&](const json& a, auto&& each) { return eachStoredComponent(a, false, each); };
  // Draco's accessors keep the bounds of the data before quantisation (KHR_draco_mesh_compression):
  // what it decodes to may lie a quantisation step away, so their min/max are not compared.
  std::set<std::size_t> dracoAccessors;
  c.forEach("meshes", [&](const json& m, const std::string&, std::size_t) {
    const auto prims = m.find("primitives");
    if (prims == m.end() || !prims->is_array()) return;
    for (const json& prim : *prims) {
      const auto ext = prim.find("extensions");
      if (!prim.is_object() || ext == prim.end() || !ext->is_object() || !ext->contains("KHR_draco_mesh_compression"))
        continue;
      const auto attributes = prim.find("attributes");
      if (attributes != prim.end() && attributes->is_object())
        for (const json& a : *attributes)
          if (isInteger(a)) dracoAccessors.insert(static_cast<std::size_t>(asInt64(a)));
    }
  });
  c.forEach("accessors", [&](const json& a, const std::string& p, std::size_t i) {
    const auto mn = a.find("min"), mx = a.find("max");
    const bool isFloat = a.contains("componentType") && a["componentType"] == kFloat;
    const bool bounded = (mn != a.end() || mx != a.end()) && !dracoAccessors.count(i);
    if (!bounded && !isFloat) return;
    if (!bounded) {  // only the finite check: the fast scan, and the walk only to name a bad value
      const std::optional<Stored> stored = storedLayout(a, false);
      if (!stored || allFloatsFinite(stored->data, stored->count, stored->step, stored->components)) return;
    }
    // Sized before the walk (eachComponent visits exactly the type's components), so it stays a tight loop.
    const auto t = a.find("type");
    const std::size_t components = t != a.end() && t->is_string() ? componentCount(t->get<std::string>()) : 0;
    std::vector<double> low(components, kInfinity), high(components, -kInfinity);
    std::int64_t notFinite = -1;  // the first component (element * components + k) that is NaN or infinite
    const bool read = eachComponent(a, [&](std::int64_t e, std::size_t k, double v) {
      low[k] = std::min(low[k], v);
      high[k] = std::max(high[k], v);
      if (notFinite < 0 && !std::isfinite(v))
        notFinite = e * static_cast<std::int64_t>(components) + static_cast<std::int64_t>(k);
    });
    if (!read) return;
    if (notFinite >= 0) {
      c.refuse("ACCESSOR_INVALID_FLOAT", p,
               "accessor element at index " + std::to_string(notFinite) + " is not finite");
      return;
    }
    if (!bounded) return;
    for (const auto& [bound, actual, name] : {std::tuple{mn, &low, "min"}, std::tuple{mx, &high, "max"}}) {
      if (bound == a.end() || !bound->is_array()) continue;
      for (std::size_t k = 0; k < bound->size() && k < actual->size(); ++k) {
        if (!(*bound)[k].is_number()) continue;
        const double declared = isFloat ? static_cast<float>((*bound)[k].get<double>()) : (*bound)[k].get<double>();
        const double value = (*actual)[k];
        const std::string bp = at(at(p, name), k);
        const bool isMax = std::string(name) == "max";
        if (isMax ? value > declared : value < declared)
          c.tolerate(isMax ? "ACCESSOR_ELEMENT_OUT_OF_MAX_BOUND" : "ACCESSOR_ELEMENT_OUT_OF_MIN_BOUND", bp,
                     "an element is " + std::string(isMax ? "greater" : "less") + " than the declared " + name + " " +
                         shown((*bound)[k]));
        if (value != declared)
          c.tolerate(
              isMax ? "ACCESSOR_MAX_MISMATCH" : "ACCESSOR_MIN_MISMATCH", bp,
              "declared " + std::string(name) + " " + shown((*bound)[k]) + " is not the actual " + numberText(value));
      }
    }
  });
  forEachPrimitive(c, [&](const json&, const json& attributes, const std::string& pp) {
    const auto normal = attributes.find("NORMAL");
    if (normal == attributes.end() || !isInteger(*normal)) return;
    const json* a = c.element("accessors", static_cast<std::size_t>(asInt64(*normal)));
    if (!a || !a->contains("componentType") || (*a)["componentType"] != kFloat || !a->contains("type") ||
        (*a)["type"] != "VEC3")
      return;
    double squared = 0;
    std::int64_t bad = -1;
    eachComponent(*a, [&](std::int64_t e, std::size_t component, double v) {
      squared = component == 0 ? v * v : squared + v * v;
      if (component == 2 && bad < 0 && std::abs(std::sqrt(squared) - 1.0) > 5e-4) bad = e;
    });
    if (bad >= 0)
      c.tolerate("ACCESSOR_VECTOR3_NON_UNIT", at(at(pp, "attributes"), "NORMAL"),
                 "normal " + std::to_string(bad) + " is not of unit length (normalised)");
  });
  // Every index of a primitive below its POSITION count (ACCESSOR_INDEX_OOB): the builder trusts this.
  forEachPrimitive(c, [&](const json& prim, const json& attributes, const std::string& pp) {
    const auto position = indexAt(attributes, "POSITION");
    const auto indices = indexAt(prim, "indices");
    const json* positions = position ? c.element("accessors", *position) : nullptr;
    const json* a = indices ? c.element("accessors", *indices) : nullptr;
    const auto vertices = positions ? indexAt(*positions, "count") : std::nullopt;
    if (!a || !vertices) return;
    const std::optional<Stored> stored = storedLayout(*a, false);
    if (stored && stored->components == 1 &&
        (stored->type == kUnsignedByte || stored->type == kUnsignedShort || stored->type == kUnsignedInt) &&
        largestIndex(stored->data, stored->count, stored->step, stored->type) < *vertices)
      return;  // the walk below only names the first index out of range
    std::int64_t bad = -1;
    double value = 0;
    eachComponent(*a, [&](std::int64_t e, std::size_t, double v) {
      if (bad < 0 && v >= static_cast<double>(*vertices)) bad = e, value = v;
    });
    if (bad >= 0)
      c.refuse("ACCESSOR_INDEX_OOB", at(pp, "indices"),
               "index " + numberText(value) + " at position " + std::to_string(bad) +
                   " is out of range (POSITION has " + std::to_string(*vertices) + " vertices)");
  });
  checkJointsAndWeights(c, eachStoredComponent);
  c.forEach("images", [&](const json& im, const std::string& p, std::size_t i) {
    const Bytes* bytes = i < images.size() && images[i] ? &*images[i] : nullptr;
    Bytes fromView;
    if (!bytes) {
      const auto bv = im.find("bufferView");
      if (bv == im.end() || !isInteger(*bv)) return;
      std::size_t size = 0;
      const unsigned char* data = viewBytes(static_cast<std::size_t>(asInt64(*bv)), size);
      if (!data) return;
      fromView.assign(data, data + std::min<std::size_t>(size, 16));
      bytes = &fromView;
    }
    const std::string found = sniffImage(*bytes);
    const auto mime = im.find("mimeType");
    if (found.empty()) {
      c.warn("IMAGE_UNRECOGNIZED_FORMAT", p, "the image format is not recognised; the image is not drawn");
    } else if (mime != im.end() && mime->is_string() && *mime != found) {
      c.refuse("IMAGE_MIME_TYPE_INVALID", p, "the data is " + found + " but mimeType says " + shown(*mime));
    } else if (found != "image/png" && found != "image/jpeg" && !enabledByExtension(root, found)) {
      c.refuse("IMAGE_NON_ENABLED_MIME_TYPE", p, found + " images need an extension quatview does not support");
    }
  });
}

}  // namespace quatview
