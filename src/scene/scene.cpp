#include "scene/scene.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace quatview {

int variantMaterial(int material, const std::vector<int>& variantMaterials, int variant) {
  if (variant < 0 || static_cast<std::size_t>(variant) >= variantMaterials.size()) return material;
  const int mapped = variantMaterials[static_cast<std::size_t>(variant)];
  return mapped >= 0 ? mapped : material;
}

bool Material::has(MaterialFeature feature) const {
  switch (feature) {
    case MaterialFeature::Core: return true;
    case MaterialFeature::Clearcoat: return clearcoat.has_value();
    case MaterialFeature::Sheen: return sheen.has_value();
    case MaterialFeature::Iridescence: return iridescence.has_value();
    case MaterialFeature::Anisotropy: return anisotropy.has_value();
    case MaterialFeature::SpecularGlossiness: return specularGlossiness.has_value();
    case MaterialFeature::DiffuseTransmission: return diffuseTransmission.has_value();
    case MaterialFeature::Transmission: return transmission.has_value();
    case MaterialFeature::Volume: return volume.has_value();
  }
  return false;
}

TangentSource Material::tangentSource() const {
  const bool anisotropic = anisotropy.has_value();
  if (normalTexture.present()) return {normalTexture.texCoord, anisotropic};
  if (clearcoat && clearcoat->normalTexture.present()) return {clearcoat->normalTexture.texCoord, anisotropic};
  if (anisotropic) return {anisotropy->texture.present() ? anisotropy->texture.texCoord : 0, true};
  return {};
}

std::array<const TextureRef*, kTextureSlotCount> Material::slots() const {
  static const TextureRef kNone;
  const auto of = [](const auto& layer, auto member) -> const TextureRef* {
    return layer ? &((*layer).*member) : &kNone;
  };
  return {&baseColorTexture,
          &metallicRoughnessTexture,
          &normalTexture,
          &occlusionTexture,
          &emissiveTexture,
          &specularTexture,
          &specularColorTexture,
          of(clearcoat, &Clearcoat::texture),
          of(clearcoat, &Clearcoat::roughnessTexture),
          of(clearcoat, &Clearcoat::normalTexture),
          of(sheen, &Sheen::colorTexture),
          of(sheen, &Sheen::roughnessTexture),
          of(iridescence, &Iridescence::texture),
          of(iridescence, &Iridescence::thicknessTexture),
          of(anisotropy, &Anisotropy::texture),
          of(specularGlossiness, &SpecularGlossiness::texture),
          of(diffuseTransmission, &DiffuseTransmission::texture),
          of(diffuseTransmission, &DiffuseTransmission::colorTexture),
          of(transmission, &Transmission::texture),
          of(volume, &Volume::thicknessTexture)};
}

glm::mat3 TextureTransform::matrix() const {
  // KHR_texture_transform: T * R * S, with R the 3x3 whose columns are (cos, -sin, 0) and (sin, cos, 0).
  const float c = std::cos(rotation), s = std::sin(rotation);
  const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  return t * r * sc;
}

glm::vec4 VertexStream::at(std::size_t vertex) const {
  glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
  const auto n = static_cast<std::size_t>(components);
  for (std::size_t c = 0; c < n && c < 4; ++c) v[static_cast<glm::length_t>(c)] = values[vertex * n + c];
  return v;
}

void releaseUploadedData(Scene& scene) {
  for (Mesh& mesh : scene.meshes)
    for (Primitive& primitive : mesh.primitives) {
      for (VertexStream& stream : primitive.streams) std::vector<float>().swap(stream.values);
      std::vector<std::uint32_t>().swap(primitive.indices);
      for (MorphTarget& target : primitive.targets) target = MorphTarget();
    }
  for (Texture& texture : scene.textures) std::vector<std::uint8_t>().swap(texture.rgba);
}

const VertexStream* Primitive::find(Attribute attribute, int set) const {
  for (const VertexStream& s : streams)
    if (s.attribute == attribute && s.set == set) return &s;
  return nullptr;
}

VertexStream* Primitive::find(Attribute attribute, int set) {
  return const_cast<VertexStream*>(static_cast<const Primitive*>(this)->find(attribute, set));
}

glm::mat4 toMatrix(const Transform& transform) {
  if (const auto* matrix = std::get_if<glm::mat4>(&transform)) return *matrix;
  return std::get<TRS>(transform).toMatrix();
}

TRS& animatedTrs(Transform& transform) {
  if (!std::holds_alternative<TRS>(transform)) transform = TRS();
  return std::get<TRS>(transform);
}

glm::mat4 TRS::toMatrix() const {
  const glm::mat4 t = glm::translate(glm::mat4(1.0f), translation);
  const glm::mat4 s = glm::scale(glm::mat4(1.0f), scale);
  return t * glm::mat4_cast(rotation) * s;  // glTF: T * R * S
}

std::size_t drawnCopies(const Node& node, const Primitive& primitive) {
  const bool skinned = node.skin >= 0 && primitive.find(Attribute::Joints, 0) && primitive.find(Attribute::Weights, 0);
  return node.instances.empty() || skinned ? 1 : node.instances.size();
}

std::size_t Scene::drawnVertexCount() const {
  std::size_t count = 0;
  for (int n : drawnNodes) {
    const Node& node = nodes[static_cast<std::size_t>(n)];
    for (const Primitive& p : meshes[static_cast<std::size_t>(node.mesh)].primitives)
      count += p.sourceVertexCount * drawnCopies(node, p);
  }
  return count;
}

std::size_t Scene::drawnTriangleCount() const {
  std::size_t count = 0;
  for (int n : drawnNodes) {
    const Node& node = nodes[static_cast<std::size_t>(n)];
    for (const Primitive& p : meshes[static_cast<std::size_t>(node.mesh)].primitives)
      count += p.triangleCount() * drawnCopies(node, p);
  }
  return count;
}

std::size_t Scene::instanceCount() const {
  std::size_t count = 0;
  for (int n : drawnNodes) count += nodes[static_cast<std::size_t>(n)].instances.size();
  return count;
}

}  // namespace quatview
