#include "gltf/gltf_document.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>

#include "gltf/gltf_checks.h"

namespace quatview {
namespace {

using json = nlohmann::json;

// --- Reading one property; the pre-pass checked its type, so a mismatch only means "absent" ----------

const json* member(const json& object, const char* key) {
  if (!object.is_object()) return nullptr;
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& objectOrNull(const json& object, const char* key) {
  static const json kNull;
  const json* value = member(object, key);
  return value && value->is_object() ? *value : kNull;
}

int integer(const json& object, const char* key, int fallback) {
  const json* value = member(object, key);
  return value && isInteger(*value) ? static_cast<int>(asInt64(*value)) : fallback;
}

// A count, offset or length: glTF's non-negative integers.
std::size_t size(const json& object, const char* key, std::size_t fallback) {
  const json* value = member(object, key);
  if (!value || !isInteger(*value) || asInt64(*value) < 0) return fallback;
  return static_cast<std::size_t>(asInt64(*value));
}

double number(const json& object, const char* key, double fallback) {
  const json* value = member(object, key);
  return value && value->is_number() ? value->get<double>() : fallback;
}

bool flag(const json& object, const char* key, bool fallback) {
  const json* value = member(object, key);
  return value && value->is_boolean() ? value->get<bool>() : fallback;
}

std::string text(const json& object, const char* key, const std::string& fallback = "") {
  const json* value = member(object, key);
  return value && value->is_string() ? value->get<std::string>() : fallback;
}

// A number array as tinygltf keeps it: empty when absent.
std::vector<double> numbers(const json& object, const char* key) {
  std::vector<double> out;
  const json* value = member(object, key);
  if (!value || !value->is_array()) return out;
  out.reserve(value->size());
  for (const json& element : *value)
    if (element.is_number()) out.push_back(element.get<double>());
  return out;
}

std::vector<int> integers(const json& object, const char* key) {
  std::vector<int> out;
  const json* value = member(object, key);
  if (!value || !value->is_array()) return out;
  out.reserve(value->size());
  for (const json& element : *value)
    if (isInteger(element)) out.push_back(static_cast<int>(asInt64(element)));
  return out;
}

// {"POSITION": 0, ...}: attribute name to accessor index.
std::map<std::string, int> attributeMap(const json* object) {
  std::map<std::string, int> out;
  if (!object || !object->is_object()) return out;
  for (auto it = object->begin(); it != object->end(); ++it)
    if (isInteger(*it)) out[it.key()] = static_cast<int>(asInt64(*it));
  return out;
}

template <typename Each>
void forEach(const json& object, const char* key, Each each) {
  const json* array = member(object, key);
  if (!array || !array->is_array()) return;
  for (const json& element : *array) each(element);
}

// --- Extensions as tinygltf::Value -------------------------------------------------------------------

// JSON as a Value the way tinygltf holds it: null, an empty object and an empty array are no value (and
// are left out of the object or array holding them); an integer is an int (2.0 included); "extras" are
// never read.
tinygltf::Value value(const json& v) {
  switch (v.type()) {
    case json::value_t::object: {
      tinygltf::Value::Object object;
      for (auto it = v.begin(); it != v.end(); ++it) {
        if (it.key() == "extras") continue;
        tinygltf::Value entry = value(*it);
        if (entry.Type() != tinygltf::NULL_TYPE) object.emplace(it.key(), std::move(entry));
      }
      return object.empty() ? tinygltf::Value() : tinygltf::Value(std::move(object));
    }
    case json::value_t::array: {
      tinygltf::Value::Array array;
      array.reserve(v.size());
      for (const json& element : v) {
        tinygltf::Value entry = value(element);
        if (entry.Type() != tinygltf::NULL_TYPE) array.push_back(std::move(entry));
      }
      return array.empty() ? tinygltf::Value() : tinygltf::Value(std::move(array));
    }
    case json::value_t::string: return tinygltf::Value(v.get<std::string>());
    case json::value_t::boolean: return tinygltf::Value(v.get<bool>());
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      if (isInteger(v)) return tinygltf::Value(static_cast<int>(asInt64(v)));
      return tinygltf::Value(v.get<double>());
    default: return tinygltf::Value();
  }
}

// An object's "extensions": each extension that is an object, by name (an empty one stays an empty object).
tinygltf::ExtensionMap extensions(const json& object) {
  tinygltf::ExtensionMap out;
  const json& all = objectOrNull(object, "extensions");
  if (!all.is_object()) return out;
  for (auto it = all.begin(); it != all.end(); ++it) {
    if (!it->is_object()) continue;
    tinygltf::Value extension = value(*it);
    out[it.key()] =
        extension.Type() == tinygltf::NULL_TYPE ? tinygltf::Value(tinygltf::Value::Object{}) : std::move(extension);
  }
  return out;
}

// --- One converter per glTF object ---------------------------------------------------------------------

void textureInfo(const json& object, const char* key, tinygltf::TextureInfo& out) {
  const json& info = objectOrNull(object, key);
  if (!member(info, "index")) return;
  out.index = integer(info, "index", -1);
  out.texCoord = integer(info, "texCoord", 0);
  out.extensions = extensions(info);
}

tinygltf::Material material(const json& o) {
  tinygltf::Material m;
  m.name = text(o, "name");
  if (const json* emissive = member(o, "emissiveFactor"); emissive && emissive->is_array())
    m.emissiveFactor = numbers(o, "emissiveFactor");
  else
    m.emissiveFactor = {0.0, 0.0, 0.0};
  m.alphaMode = text(o, "alphaMode", m.alphaMode);
  m.alphaCutoff = number(o, "alphaCutoff", m.alphaCutoff);
  m.doubleSided = flag(o, "doubleSided", m.doubleSided);
  if (const json& pbr = objectOrNull(o, "pbrMetallicRoughness"); pbr.is_object()) {
    tinygltf::PbrMetallicRoughness& out = m.pbrMetallicRoughness;
    if (const json* factor = member(pbr, "baseColorFactor"); factor && factor->is_array())
      out.baseColorFactor = numbers(pbr, "baseColorFactor");
    textureInfo(pbr, "baseColorTexture", out.baseColorTexture);
    textureInfo(pbr, "metallicRoughnessTexture", out.metallicRoughnessTexture);
    out.metallicFactor = number(pbr, "metallicFactor", out.metallicFactor);
    out.roughnessFactor = number(pbr, "roughnessFactor", out.roughnessFactor);
    out.extensions = extensions(pbr);
  }
  if (const json& normal = objectOrNull(o, "normalTexture"); member(normal, "index")) {
    m.normalTexture.index = integer(normal, "index", -1);
    m.normalTexture.texCoord = integer(normal, "texCoord", 0);
    m.normalTexture.scale = number(normal, "scale", m.normalTexture.scale);
    m.normalTexture.extensions = extensions(normal);
  }
  if (const json& occlusion = objectOrNull(o, "occlusionTexture"); member(occlusion, "index")) {
    m.occlusionTexture.index = integer(occlusion, "index", -1);
    m.occlusionTexture.texCoord = integer(occlusion, "texCoord", 0);
    m.occlusionTexture.strength = number(occlusion, "strength", m.occlusionTexture.strength);
    m.occlusionTexture.extensions = extensions(occlusion);
  }
  textureInfo(o, "emissiveTexture", m.emissiveTexture);
  m.extensions = extensions(o);
  return m;
}

tinygltf::Primitive primitive(const json& o) {
  tinygltf::Primitive p;
  p.attributes = attributeMap(member(o, "attributes"));
  p.material = integer(o, "material", -1);
  p.indices = integer(o, "indices", -1);  // an accessor without bufferView reads as zeros (gltf_accessors.h)
  p.mode = integer(o, "mode", TINYGLTF_MODE_TRIANGLES);
  forEach(o, "targets", [&](const json& target) {
    if (target.is_object()) p.targets.push_back(attributeMap(&target));
  });
  p.extensions = extensions(o);
  return p;
}

tinygltf::Mesh mesh(const json& o) {
  tinygltf::Mesh m;
  m.name = text(o, "name");
  forEach(o, "primitives", [&](const json& p) { m.primitives.push_back(primitive(p)); });
  m.weights = numbers(o, "weights");
  m.extensions = extensions(o);
  return m;
}

tinygltf::Node node(const json& o) {
  tinygltf::Node n;
  n.name = text(o, "name");
  n.skin = integer(o, "skin", -1);
  n.camera = integer(o, "camera", -1);
  n.mesh = integer(o, "mesh", -1);
  if (const json* matrix = member(o, "matrix"); matrix && matrix->is_array()) {
    n.matrix = numbers(o, "matrix");
  } else {
    n.rotation = numbers(o, "rotation");
    n.scale = numbers(o, "scale");
    n.translation = numbers(o, "translation");
  }
  n.children = integers(o, "children");
  n.weights = numbers(o, "weights");
  n.extensions = extensions(o);
  return n;
}

int typeNumber(const std::string& type) {
  static const std::map<std::string, int> kTypes = {{"SCALAR", TINYGLTF_TYPE_SCALAR}, {"VEC2", TINYGLTF_TYPE_VEC2},
                                                    {"VEC3", TINYGLTF_TYPE_VEC3},     {"VEC4", TINYGLTF_TYPE_VEC4},
                                                    {"MAT2", TINYGLTF_TYPE_MAT2},     {"MAT3", TINYGLTF_TYPE_MAT3},
                                                    {"MAT4", TINYGLTF_TYPE_MAT4}};
  const auto it = kTypes.find(type);
  // A type glTF does not define: nothing reads such an accessor (the pre-pass refuses one that is read).
  return it == kTypes.end() ? TINYGLTF_TYPE_SCALAR : it->second;
}

tinygltf::Accessor accessor(const json& o) {
  tinygltf::Accessor a;
  a.name = text(o, "name");
  a.bufferView = integer(o, "bufferView", -1);
  a.byteOffset = size(o, "byteOffset", 0);
  a.normalized = flag(o, "normalized", false);
  a.componentType = integer(o, "componentType", -1);
  a.count = size(o, "count", 0);
  a.type = typeNumber(text(o, "type"));
  a.minValues = numbers(o, "min");
  a.maxValues = numbers(o, "max");
  if (const json& sparse = objectOrNull(o, "sparse"); sparse.is_object()) {
    a.sparse.isSparse = true;
    a.sparse.count = integer(sparse, "count", 0);
    const json& indices = objectOrNull(sparse, "indices");
    a.sparse.indices.bufferView = integer(indices, "bufferView", 0);
    a.sparse.indices.byteOffset = integer(indices, "byteOffset", 0);
    a.sparse.indices.componentType = integer(indices, "componentType", 0);
    const json& values = objectOrNull(sparse, "values");
    a.sparse.values.bufferView = integer(values, "bufferView", 0);
    a.sparse.values.byteOffset = integer(values, "byteOffset", 0);
  }
  a.extensions = extensions(o);
  return a;
}

tinygltf::BufferView bufferView(const json& o) {
  tinygltf::BufferView v;
  v.name = text(o, "name");
  v.buffer = integer(o, "buffer", -1);
  v.byteOffset = size(o, "byteOffset", 0);
  v.byteLength = size(o, "byteLength", 0);
  v.byteStride = size(o, "byteStride", 0);
  const int target = integer(o, "target", 0);
  v.target = target == TINYGLTF_TARGET_ARRAY_BUFFER || target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER ? target : 0;
  v.extensions = extensions(o);
  return v;
}

tinygltf::Image image(const json& o) {
  tinygltf::Image i;
  i.name = text(o, "name");
  i.uri = text(o, "uri");
  i.mimeType = text(o, "mimeType");
  i.bufferView = integer(o, "bufferView", -1);
  i.extensions = extensions(o);
  return i;
}

tinygltf::Texture texture(const json& o) {
  tinygltf::Texture t;
  t.name = text(o, "name");
  t.sampler = integer(o, "sampler", -1);
  t.source = integer(o, "source", -1);
  t.extensions = extensions(o);
  return t;
}

tinygltf::Sampler sampler(const json& o) {
  tinygltf::Sampler s;
  s.name = text(o, "name");
  s.minFilter = integer(o, "minFilter", -1);
  s.magFilter = integer(o, "magFilter", -1);
  s.wrapS = integer(o, "wrapS", TINYGLTF_TEXTURE_WRAP_REPEAT);
  s.wrapT = integer(o, "wrapT", TINYGLTF_TEXTURE_WRAP_REPEAT);
  s.extensions = extensions(o);
  return s;
}

tinygltf::Skin skin(const json& o) {
  tinygltf::Skin s;
  s.name = text(o, "name");
  s.joints = integers(o, "joints");
  s.skeleton = integer(o, "skeleton", -1);
  s.inverseBindMatrices = integer(o, "inverseBindMatrices", -1);
  s.extensions = extensions(o);
  return s;
}

tinygltf::Camera camera(const json& o) {
  tinygltf::Camera c;
  c.name = text(o, "name");
  c.type = text(o, "type");
  if (const json& p = objectOrNull(o, "perspective"); c.type == "perspective" && p.is_object()) {
    c.perspective.yfov = number(p, "yfov", 0.0);
    c.perspective.znear = number(p, "znear", 0.0);
    c.perspective.aspectRatio = number(p, "aspectRatio", 0.0);
    c.perspective.zfar = number(p, "zfar", 0.0);
    c.perspective.extensions = extensions(p);
  }
  if (const json& p = objectOrNull(o, "orthographic"); c.type == "orthographic" && p.is_object()) {
    c.orthographic.xmag = number(p, "xmag", 0.0);
    c.orthographic.ymag = number(p, "ymag", 0.0);
    c.orthographic.zfar = number(p, "zfar", 0.0);
    c.orthographic.znear = number(p, "znear", 0.0);
    c.orthographic.extensions = extensions(p);
  }
  c.extensions = extensions(o);
  return c;
}

// A light of KHR_lights_punctual (the document's extension holds them).
tinygltf::Light light(const json& o) {
  tinygltf::Light l;
  l.name = text(o, "name");
  l.type = text(o, "type");
  if (const json& spot = objectOrNull(o, "spot"); l.type == "spot" && spot.is_object()) {
    l.spot.innerConeAngle = number(spot, "innerConeAngle", l.spot.innerConeAngle);
    l.spot.outerConeAngle = number(spot, "outerConeAngle", l.spot.outerConeAngle);
    l.spot.extensions = extensions(spot);
  }
  l.color = numbers(o, "color");
  l.range = number(o, "range", l.range);
  l.intensity = number(o, "intensity", l.intensity);
  l.extensions = extensions(o);
  return l;
}

tinygltf::Animation animation(const json& o) {
  tinygltf::Animation a;
  a.name = text(o, "name");
  forEach(o, "channels", [&](const json& c) {
    tinygltf::AnimationChannel channel;
    channel.sampler = integer(c, "sampler", -1);
    const json& target = objectOrNull(c, "target");
    channel.target_node = integer(target, "node", -1);  // none: KHR_animation_pointer's channels
    channel.target_path = text(target, "path");
    channel.target_extensions = extensions(target);
    channel.extensions = extensions(c);
    a.channels.push_back(std::move(channel));
  });
  forEach(o, "samplers", [&](const json& s) {
    tinygltf::AnimationSampler sampler;
    sampler.input = integer(s, "input", -1);
    sampler.output = integer(s, "output", -1);
    sampler.interpolation = text(s, "interpolation", sampler.interpolation);
    sampler.extensions = extensions(s);
    a.samplers.push_back(std::move(sampler));
  });
  a.extensions = extensions(o);
  return a;
}

template <typename T, typename Convert>
std::vector<T> all(const json& root, const char* key, Convert convert) {
  std::vector<T> out;
  const json* array = member(root, key);
  if (!array || !array->is_array()) return out;
  out.reserve(array->size());
  for (const json& element : *array) out.push_back(convert(element));
  return out;
}

std::vector<std::string> strings(const json& root, const char* key) {
  std::vector<std::string> out;
  forEach(root, key, [&](const json& s) { out.push_back(s.is_string() ? s.get<std::string>() : std::string()); });
  return out;
}

}  // namespace

tinygltf::Model documentModel(const nlohmann::json& root, std::vector<Bytes> buffers) {
  tinygltf::Model model;
  const json& asset = objectOrNull(root, "asset");
  model.asset.version = text(asset, "version");
  model.asset.generator = text(asset, "generator");
  model.asset.minVersion = text(asset, "minVersion");
  model.asset.copyright = text(asset, "copyright");
  model.asset.extensions = extensions(asset);
  model.extensionsUsed = strings(root, "extensionsUsed");
  model.extensionsRequired = strings(root, "extensionsRequired");

  std::size_t b = 0;
  forEach(root, "buffers", [&](const json& o) {
    tinygltf::Buffer buffer;
    buffer.name = text(o, "name");
    buffer.uri = text(o, "uri");
    if (b < buffers.size()) buffer.data = std::move(buffers[b]);
    buffer.extensions = extensions(o);
    model.buffers.push_back(std::move(buffer));
    ++b;
  });
  model.bufferViews = all<tinygltf::BufferView>(root, "bufferViews", bufferView);
  model.accessors = all<tinygltf::Accessor>(root, "accessors", accessor);
  model.meshes = all<tinygltf::Mesh>(root, "meshes", mesh);
  model.nodes = all<tinygltf::Node>(root, "nodes", node);
  model.scenes = all<tinygltf::Scene>(root, "scenes", [](const json& o) {
    tinygltf::Scene scene;
    scene.name = text(o, "name");
    scene.nodes = integers(o, "nodes");
    scene.extensions = extensions(o);
    return scene;
  });
  model.defaultScene = integer(root, "scene", -1);
  model.materials = all<tinygltf::Material>(root, "materials", material);
  model.images = all<tinygltf::Image>(root, "images", image);
  model.textures = all<tinygltf::Texture>(root, "textures", texture);
  model.animations = all<tinygltf::Animation>(root, "animations", animation);
  model.skins = all<tinygltf::Skin>(root, "skins", skin);
  model.samplers = all<tinygltf::Sampler>(root, "samplers", sampler);
  model.cameras = all<tinygltf::Camera>(root, "cameras", camera);
  model.extensions = extensions(root);
  model.lights =
      all<tinygltf::Light>(objectOrNull(objectOrNull(root, "extensions"), "KHR_lights_punctual"), "lights", light);
  return model;
}

}  // namespace quatview
