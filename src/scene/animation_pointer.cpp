#include "scene/animation_pointer.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace quatview {
namespace {

using F = AnimationField;
using O = PointerObject;

// Where each texture slot of the Asset Object Model sits in a material (specular-glossiness has none).
struct SlotPath {
  TextureSlot slot;
  const char* path;
};
constexpr SlotPath kSlotPaths[] = {
    {TextureSlot::BaseColor, "pbrMetallicRoughness/baseColorTexture"},
    {TextureSlot::MetallicRoughness, "pbrMetallicRoughness/metallicRoughnessTexture"},
    {TextureSlot::Normal, "normalTexture"},
    {TextureSlot::Occlusion, "occlusionTexture"},
    {TextureSlot::Emissive, "emissiveTexture"},
    {TextureSlot::Specular, "extensions/KHR_materials_specular/specularTexture"},
    {TextureSlot::SpecularColor, "extensions/KHR_materials_specular/specularColorTexture"},
    {TextureSlot::Clearcoat, "extensions/KHR_materials_clearcoat/clearcoatTexture"},
    {TextureSlot::ClearcoatRoughness, "extensions/KHR_materials_clearcoat/clearcoatRoughnessTexture"},
    {TextureSlot::ClearcoatNormal, "extensions/KHR_materials_clearcoat/clearcoatNormalTexture"},
    {TextureSlot::SheenColor, "extensions/KHR_materials_sheen/sheenColorTexture"},
    {TextureSlot::SheenRoughness, "extensions/KHR_materials_sheen/sheenRoughnessTexture"},
    {TextureSlot::Iridescence, "extensions/KHR_materials_iridescence/iridescenceTexture"},
    {TextureSlot::IridescenceThickness, "extensions/KHR_materials_iridescence/iridescenceThicknessTexture"},
    {TextureSlot::Anisotropy, "extensions/KHR_materials_anisotropy/anisotropyTexture"},
    {TextureSlot::DiffuseTransmission, "extensions/KHR_materials_diffuse_transmission/diffuseTransmissionTexture"},
    {TextureSlot::DiffuseTransmissionColor,
     "extensions/KHR_materials_diffuse_transmission/diffuseTransmissionColorTexture"},
    {TextureSlot::Transmission, "extensions/KHR_materials_transmission/transmissionTexture"},
    {TextureSlot::Thickness, "extensions/KHR_materials_volume/thicknessTexture"},
};

std::vector<PointerProperty> makeProperties() {
  std::vector<PointerProperty> rows = {
      {O::Node, "translation", F::NodeTranslation, 3, true},
      {O::Node, "rotation", F::NodeRotation, 4, true},
      {O::Node, "scale", F::NodeScale, 3, true},
      {O::Node, "weights", F::NodeWeights, 0, false},
      {O::Material, "pbrMetallicRoughness/baseColorFactor", F::BaseColorFactor, 4, true},
      {O::Material, "pbrMetallicRoughness/metallicFactor", F::MetallicFactor, 1, true},
      {O::Material, "pbrMetallicRoughness/roughnessFactor", F::RoughnessFactor, 1, true},
      {O::Material, "emissiveFactor", F::EmissiveFactor, 3, true},
      {O::Material, "alphaCutoff", F::AlphaCutoff, 1, true},
      {O::Material, "normalTexture/scale", F::NormalScale, 1, true},
      {O::Material, "occlusionTexture/strength", F::OcclusionStrength, 1, true},
      {O::Material, "extensions/KHR_materials_emissive_strength/emissiveStrength", F::EmissiveStrength, 1, true},
      {O::Material, "extensions/KHR_materials_ior/ior", F::Ior, 1, true},
      {O::Material, "extensions/KHR_materials_specular/specularFactor", F::SpecularFactor, 1, true},
      {O::Material, "extensions/KHR_materials_specular/specularColorFactor", F::SpecularColorFactor, 3, true},
      {O::Material, "extensions/KHR_materials_clearcoat/clearcoatFactor", F::ClearcoatFactor, 1, true},
      {O::Material, "extensions/KHR_materials_clearcoat/clearcoatRoughnessFactor", F::ClearcoatRoughnessFactor, 1,
       true},
      {O::Material, "extensions/KHR_materials_clearcoat/clearcoatNormalTexture/scale", F::ClearcoatNormalScale, 1,
       true},
      {O::Material, "extensions/KHR_materials_sheen/sheenColorFactor", F::SheenColorFactor, 3, true},
      {O::Material, "extensions/KHR_materials_sheen/sheenRoughnessFactor", F::SheenRoughnessFactor, 1, true},
      {O::Material, "extensions/KHR_materials_iridescence/iridescenceFactor", F::IridescenceFactor, 1, true},
      {O::Material, "extensions/KHR_materials_iridescence/iridescenceIor", F::IridescenceIor, 1, true},
      {O::Material, "extensions/KHR_materials_iridescence/iridescenceThicknessMinimum", F::IridescenceThicknessMinimum,
       1, true},
      {O::Material, "extensions/KHR_materials_iridescence/iridescenceThicknessMaximum", F::IridescenceThicknessMaximum,
       1, true},
      {O::Material, "extensions/KHR_materials_anisotropy/anisotropyStrength", F::AnisotropyStrength, 1, true},
      {O::Material, "extensions/KHR_materials_anisotropy/anisotropyRotation", F::AnisotropyRotation, 1, true},
      {O::Material, "extensions/KHR_materials_diffuse_transmission/diffuseTransmissionFactor",
       F::DiffuseTransmissionFactor, 1, true},
      {O::Material, "extensions/KHR_materials_diffuse_transmission/diffuseTransmissionColorFactor",
       F::DiffuseTransmissionColorFactor, 3, true},
      {O::Material, "extensions/KHR_materials_transmission/transmissionFactor", F::TransmissionFactor, 1, true},
      {O::Material, "extensions/KHR_materials_volume/thicknessFactor", F::ThicknessFactor, 1, true},
      // No default: absent is infinite, which no animated value can start from.
      {O::Material, "extensions/KHR_materials_volume/attenuationDistance", F::AttenuationDistance, 1, false},
      {O::Material, "extensions/KHR_materials_volume/attenuationColor", F::AttenuationColor, 3, true},
      {O::Material, "extensions/KHR_materials_dispersion/dispersion", F::Dispersion, 1, true},
      {O::Light, "color", F::LightColor, 3, true},
      {O::Light, "intensity", F::LightIntensity, 1, true},
      {O::Light, "range", F::LightRange, 1, false},
      {O::Light, "spot/innerConeAngle", F::LightInnerConeAngle, 1, true},
      {O::Light, "spot/outerConeAngle", F::LightOuterConeAngle, 1, true},
      {O::Camera, "perspective/yfov", F::CameraYfov, 1, false},
      {O::Camera, "perspective/aspectRatio", F::CameraAspectRatio, 1, false},
      {O::Camera, "perspective/znear", F::CameraZnear, 1, false},
      {O::Camera, "perspective/zfar", F::CameraZfar, 1, false},
      {O::Camera, "orthographic/xmag", F::CameraXmag, 1, false},
      {O::Camera, "orthographic/ymag", F::CameraYmag, 1, false},
      {O::Camera, "orthographic/znear", F::CameraZnear, 1, false},
      {O::Camera, "orthographic/zfar", F::CameraZfar, 1, false},
  };
  for (const SlotPath& s : kSlotPaths) {
    const std::string base = std::string(s.path) + "/extensions/KHR_texture_transform/";
    const int slot = static_cast<int>(s.slot);
    rows.push_back({O::Material, base + "offset", F::TextureOffset, 2, true, slot});
    rows.push_back({O::Material, base + "rotation", F::TextureRotation, 1, true, slot});
    rows.push_back({O::Material, base + "scale", F::TextureScale, 2, true, slot});
  }
  return rows;
}

const std::vector<PointerProperty>& properties() {
  static const std::vector<PointerProperty> rows = makeProperties();
  return rows;
}

// The decimal index of an RFC 6901 array token (no sign, no leading zero).
std::optional<int> arrayIndex(const std::string& token) {
  if (token.empty() || token.size() > 9 || (token.size() > 1 && token[0] == '0')) return std::nullopt;
  int value = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

// The material's texture slot `slot`: the pose's own copy, so writable.
TextureRef& slotOf(Material& material, int slot) {
  return *const_cast<TextureRef*>(std::as_const(material).slots()[static_cast<std::size_t>(slot)]);
}

// Where a property's floats live in a material, light or camera; nullptr for another object's field.
float* materialField(Material& m, const AnimationChannel& channel) {
  switch (channel.field) {
    case F::BaseColorFactor: return &m.baseColorFactor[0];
    case F::MetallicFactor: return &m.metallicFactor;
    case F::RoughnessFactor: return &m.roughnessFactor;
    case F::EmissiveFactor: return &m.emissiveFactor[0];
    case F::AlphaCutoff: return &m.alphaCutoff;
    case F::NormalScale: return &m.normalScale;
    case F::OcclusionStrength: return &m.occlusionStrength;
    case F::EmissiveStrength: return &m.emissiveStrength;
    case F::Ior: return &m.ior;
    case F::SpecularFactor: return &m.specularFactor;
    case F::SpecularColorFactor: return &m.specularColorFactor[0];
    case F::ClearcoatFactor: return m.clearcoat ? &m.clearcoat->factor : nullptr;
    case F::ClearcoatRoughnessFactor: return m.clearcoat ? &m.clearcoat->roughnessFactor : nullptr;
    case F::ClearcoatNormalScale: return m.clearcoat ? &m.clearcoat->normalScale : nullptr;
    case F::SheenColorFactor: return m.sheen ? &m.sheen->colorFactor[0] : nullptr;
    case F::SheenRoughnessFactor: return m.sheen ? &m.sheen->roughnessFactor : nullptr;
    case F::IridescenceFactor: return m.iridescence ? &m.iridescence->factor : nullptr;
    case F::IridescenceIor: return m.iridescence ? &m.iridescence->ior : nullptr;
    case F::IridescenceThicknessMinimum: return m.iridescence ? &m.iridescence->thicknessMinimum : nullptr;
    case F::IridescenceThicknessMaximum: return m.iridescence ? &m.iridescence->thicknessMaximum : nullptr;
    case F::AnisotropyStrength: return m.anisotropy ? &m.anisotropy->strength : nullptr;
    case F::AnisotropyRotation: return m.anisotropy ? &m.anisotropy->rotation : nullptr;
    case F::DiffuseTransmissionFactor: return m.diffuseTransmission ? &m.diffuseTransmission->factor : nullptr;
    case F::DiffuseTransmissionColorFactor:
      return m.diffuseTransmission ? &m.diffuseTransmission->colorFactor[0] : nullptr;
    case F::TransmissionFactor: return m.transmission ? &m.transmission->factor : nullptr;
    case F::ThicknessFactor: return m.volume ? &m.volume->thicknessFactor : nullptr;
    case F::AttenuationDistance: return m.volume ? &m.volume->attenuationDistance : nullptr;
    case F::AttenuationColor: return m.volume ? &m.volume->attenuationColor[0] : nullptr;
    case F::Dispersion: return m.volume ? &m.volume->dispersion : nullptr;
    case F::TextureOffset: return &slotOf(m, channel.slot).transform.offset[0];
    case F::TextureRotation: return &slotOf(m, channel.slot).transform.rotation;
    case F::TextureScale: return &slotOf(m, channel.slot).transform.scale[0];
    default: return nullptr;
  }
}

float* lightField(Light& light, AnimationField field) {
  switch (field) {
    case F::LightColor: return &light.color[0];
    case F::LightIntensity: return &light.intensity;
    case F::LightRange: return &light.range;
    case F::LightInnerConeAngle: return &light.innerConeAngle;
    case F::LightOuterConeAngle: return &light.outerConeAngle;
    default: return nullptr;
  }
}

float* cameraField(SceneCamera& camera, AnimationField field) {
  switch (field) {
    case F::CameraYfov: return &camera.yfov;
    case F::CameraAspectRatio: return &camera.aspectRatio;
    case F::CameraXmag: return &camera.xmag;
    case F::CameraYmag: return &camera.ymag;
    case F::CameraZnear: return &camera.znear;
    case F::CameraZfar: return &camera.zfar;
    default: return nullptr;
  }
}

// The field of `channel` in `materials`, `lights` or `cameras`, with its width; nullptr out of range.
template <typename Materials, typename Lights, typename Cameras>
float* fieldOf(const AnimationChannel& channel, Materials& materials, Lights& lights, Cameras& cameras) {
  const auto in = [&](const auto& items) {
    return channel.target >= 0 && static_cast<std::size_t>(channel.target) < items.size();
  };
  const auto i = static_cast<std::size_t>(channel.target);
  switch (pointerObject(channel.field)) {
    case O::Material: return in(materials) ? materialField(materials[i], channel) : nullptr;
    case O::Light: return in(lights) ? lightField(lights[i], channel.field) : nullptr;
    case O::Camera: return in(cameras) ? cameraField(cameras[i], channel.field) : nullptr;
    case O::Node: break;
  }
  return nullptr;
}

}  // namespace

PointerObject pointerObject(AnimationField field) {
  for (const PointerProperty& p : properties())
    if (p.field == field) return p.object;
  return O::Node;
}

int pointerComponents(AnimationField field) {
  for (const PointerProperty& p : properties())
    if (p.field == field) return p.components;
  return 0;
}

std::optional<std::vector<std::string>> pointerTokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  if (pointer[0] != '/') return std::nullopt;
  std::string token;
  for (std::size_t i = 1; i <= pointer.size(); ++i) {
    if (i == pointer.size() || pointer[i] == '/') {
      tokens.push_back(std::move(token));
      token.clear();
      continue;
    }
    if (pointer[i] != '~') {
      token += pointer[i];
      continue;
    }
    if (i + 1 >= pointer.size() || (pointer[i + 1] != '0' && pointer[i + 1] != '1')) return std::nullopt;
    token += pointer[++i] == '0' ? '~' : '/';
  }
  return tokens;
}

std::optional<PointerMatch> matchPointer(const std::vector<std::string>& tokens) {
  std::size_t prefix = 0;  // tokens naming the object: collection (and extension path) and index
  O object = O::Node;
  if (tokens.size() >= 2 && tokens[0] == "nodes") {
    prefix = 2;
  } else if (tokens.size() >= 2 && tokens[0] == "materials") {
    object = O::Material, prefix = 2;
  } else if (tokens.size() >= 2 && tokens[0] == "cameras") {
    object = O::Camera, prefix = 2;
  } else if (tokens.size() >= 4 && tokens[0] == "extensions" && tokens[1] == "KHR_lights_punctual" &&
             tokens[2] == "lights") {
    object = O::Light, prefix = 4;
  } else {
    return std::nullopt;
  }
  const std::optional<int> index = arrayIndex(tokens[prefix - 1]);
  if (!index) return std::nullopt;
  std::string path;
  for (std::size_t i = prefix; i < tokens.size(); ++i) path += (i > prefix ? "/" : "") + tokens[i];
  for (const PointerProperty& p : properties())
    if (p.object == object && p.path == path) return PointerMatch{&p, *index};
  return std::nullopt;
}

std::vector<float> pointerValue(const Scene& scene, const Pose& pose, const AnimationChannel& channel) {
  if (channel.path != AnimationPath::Pointer) {
    const auto n = static_cast<std::size_t>(channel.node);
    if (n >= pose.local.size()) return {};
    const TRS* trs = std::get_if<TRS>(&pose.local[n]);
    const TRS t = trs ? *trs : TRS();  // a matrix node is never animated: its channels read the identity
    switch (channel.path) {
      case AnimationPath::Translation: return {t.translation.x, t.translation.y, t.translation.z};
      case AnimationPath::Rotation: return {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
      case AnimationPath::Scale: return {t.scale.x, t.scale.y, t.scale.z};
      default: return n < pose.weights.size() ? pose.weights[n] : std::vector<float>();
    }
  }
  // The pose's copies where it animates them, else the asset's; only read through the field.
  const auto& materials = pose.materials.empty() ? scene.materials : pose.materials;
  const auto& lights = pose.lights.empty() ? scene.lights : pose.lights;
  const auto& cameras = pose.cameras.empty() ? scene.cameras : pose.cameras;
  const float* field = fieldOf(channel, const_cast<std::vector<Material>&>(materials),
                               const_cast<std::vector<Light>&>(lights), const_cast<std::vector<SceneCamera>&>(cameras));
  if (!field) return {};
  return std::vector<float>(field, field + pointerComponents(channel.field));
}

void storePointerValue(const AnimationChannel& channel, const float* value, std::vector<Material>& materials,
                       std::vector<Light>& lights, std::vector<SceneCamera>& cameras) {
  if (float* field = fieldOf(channel, materials, lights, cameras))
    std::copy_n(value, pointerComponents(channel.field), field);
}

}  // namespace quatview
