#include "render/gpu_scene.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "render/draft_mesh.h"

#include "render/shader_interface.h"

namespace quatview {
namespace {

const void* bufferOffset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);  // NOLINT(performance-no-int-to-ptr): GL's API takes offsets as pointers
}

// Deltas of every target, per vertex then target: position, normal, tangent as RGBA32F texels (w 0),
// the layout mesh.vert reads with gl_VertexID.
std::vector<float> morphTexels(const Primitive& p) {
  const std::size_t vertices = p.vertexCount();
  const std::size_t targets = p.targets.size();
  std::vector<float> texels(vertices * targets * 3 * 4, 0.0f);
  for (std::size_t t = 0; t < targets; ++t) {
    const MorphTarget& target = p.targets[t];
    const std::vector<glm::vec3>* kinds[3] = {&target.position, &target.normal, &target.tangent};
    for (std::size_t k = 0; k < 3; ++k) {
      const std::vector<glm::vec3>& deltas = *kinds[k];
      for (std::size_t v = 0; v < vertices && v < deltas.size(); ++v) {
        float* texel = &texels[((v * targets + t) * 3 + k) * 4];
        texel[0] = deltas[v].x;
        texel[1] = deltas[v].y;
        texel[2] = deltas[v].z;
      }
    }
  }
  return texels;
}

GpuPrimitive upload(const Primitive& p) {
  GpuPrimitive gpu;
  gpu.material = p.material;
  gpu.variantMaterials = p.variantMaterials;
  gpu.mode = static_cast<GLenum>(p.mode);  // the glTF mode numbers are GL's
  // Every drawn stream one after the other in one buffer, each at its fixed location, copied straight
  // from the Scene's stream (no concatenated copy: a 1M-triangle model would hold 16 MB more).
  struct Placed {
    AttributeLocation location;
    const VertexStream* stream;
    std::size_t offset;
  };
  std::vector<Placed> placed;
  std::size_t bytes = 0;
  for (const VertexStream& s : p.streams) {
    const std::optional<AttributeLocation> location = attributeLocation(s.attribute, s.set);
    if (!location || (gpu.presentLocations & (1u << static_cast<unsigned>(*location)))) continue;
    gpu.presentLocations |= 1u << static_cast<unsigned>(*location);
    placed.push_back({*location, &s, bytes});
    bytes += s.values.size() * sizeof(float);
  }
  const auto has = [&](AttributeLocation l) { return (gpu.presentLocations & (1u << static_cast<unsigned>(l))) != 0; };
  gpu.hasNormals = has(AttributeLocation::Normal);
  gpu.hasTangents = has(AttributeLocation::Tangent);
  gpu.hasJoints = has(AttributeLocation::Joints0) && has(AttributeLocation::Weights0);

  Bounds box;
  const VertexStream& positions = p.positions();
  for (std::size_t v = 0; v < positions.vertexCount(); ++v) box.extend(glm::vec3(positions.at(v)));
  if (!box.empty()) gpu.center = (box.min + box.max) * 0.5f;

  gpu.vertexCount = static_cast<GLsizei>(p.vertexCount());
  gpu.positionComponents = positions.components;
  gpu.vertexArray = GlVertexArray::make();
  glBindVertexArray(gpu.vertexArray.get());
  gpu.vertexBuffer = GlBuffer::make();
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertexBuffer.get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_STATIC_DRAW);
  for (const Placed& s : placed) {
    const std::vector<float>& values = s.stream->values;
    glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(s.offset),
                    static_cast<GLsizeiptr>(values.size() * sizeof(float)), values.data());
    const auto location = static_cast<GLuint>(s.location);
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, s.stream->components, GL_FLOAT, GL_FALSE, 0, bufferOffset(s.offset));
  }
  if (!p.indices.empty()) {
    gpu.indexBuffer = GlBuffer::make();
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indexBuffer.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(p.indices.size() * sizeof(std::uint32_t)),
                 p.indices.data(), GL_STATIC_DRAW);
    gpu.indexed = true;
    gpu.count = static_cast<GLsizei>(p.indices.size());
  } else {
    gpu.count = static_cast<GLsizei>(p.vertexCount());
  }
  glBindVertexArray(0);
  if (!p.targets.empty() && p.vertexCount() > 0) {
    gpu.morphTargets = static_cast<int>(p.targets.size());
    gpu.morphDeltas.upload(morphTexels(p), GL_RGBA32F);
  }
  return gpu;
}

GLint glFilter(Filter f) { return f == Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLint glMinFilter(const Sampler& s) {
  if (!s.mipFilter) return glFilter(s.minFilter);
  if (s.minFilter == Filter::Nearest)
    return *s.mipFilter == Filter::Nearest ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_LINEAR;
  return *s.mipFilter == Filter::Nearest ? GL_LINEAR_MIPMAP_NEAREST : GL_LINEAR_MIPMAP_LINEAR;
}

GLint glWrap(Wrap w) {
  switch (w) {
    case Wrap::Repeat: return GL_REPEAT;
    case Wrap::ClampToEdge: return GL_CLAMP_TO_EDGE;
    case Wrap::MirroredRepeat: return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

GlTexture upload(const Texture& t, ColorSpace colorSpace) {
  GlTexture id = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D, id.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // glTF's first row is the top (uv 0,0 at the top left); GL's first row is at t = 0, so uploading
  // top-first rows as they are matches glTF's uv convention with no flip.
  const GLint format = colorSpace == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  glTexImage2D(GL_TEXTURE_2D, 0, format, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, glFilter(t.sampler.magFilter));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, glMinFilter(t.sampler));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, glWrap(t.sampler.wrapS));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, glWrap(t.sampler.wrapT));
  if (t.sampler.mipFilter) glGenerateMipmap(GL_TEXTURE_2D);
  return id;
}

SlotBlock slotBlock(const TextureRef& ref) {
  SlotBlock slot;
  const glm::mat3 m = ref.transform.identity() ? glm::mat3(1.0f) : ref.transform.matrix();
  slot.row0 = glm::vec4(m[0][0], m[1][0], m[2][0], static_cast<float>(ref.texCoord));
  slot.row1 = glm::vec4(m[0][1], m[1][1], m[2][1], ref.present() ? 1.0f : 0.0f);
  return slot;
}

}  // namespace

MaterialBlock materialBlock(const Material& m) {
  MaterialBlock b;
  b.baseColorFactor = m.baseColorFactor;
  b.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, 0.0f);
  b.specularColor = glm::vec4(m.specularColorFactor, m.specularFactor);
  b.metallic = m.metallicFactor;
  b.roughness = m.roughnessFactor;
  b.normalScale = m.normalScale;
  b.occlusionStrength = m.occlusionStrength;
  b.alphaCutoff = m.alphaCutoff;
  b.ior = m.ior;
  b.alphaMode = static_cast<std::int32_t>(m.alphaMode);
  b.unlit = m.unlit ? 1 : 0;
  if (const auto& c = m.clearcoat) b.clearcoat = glm::vec4(c->factor, c->roughnessFactor, c->normalScale, 0.0f);
  if (const auto& sh = m.sheen) b.sheen = glm::vec4(sh->colorFactor, sh->roughnessFactor);
  if (const auto& i = m.iridescence)
    b.iridescence = glm::vec4(i->factor, i->ior, i->thicknessMinimum, i->thicknessMaximum);
  if (const auto& a = m.anisotropy)
    b.anisotropy = glm::vec4(a->strength, std::cos(a->rotation), std::sin(a->rotation), 0.0f);
  if (const auto& sg = m.specularGlossiness) b.specularGlossiness = glm::vec4(sg->specularFactor, sg->glossinessFactor);
  if (const auto& d = m.diffuseTransmission) b.diffuseTransmission = glm::vec4(d->colorFactor, d->factor);
  if (const auto& t = m.transmission) b.transmission = glm::vec4(t->factor, 0.0f, 0.0f, 0.0f);
  if (const auto& v = m.volume) {
    const float distance = std::isfinite(v->attenuationDistance) ? v->attenuationDistance : 0.0f;
    b.volume = glm::vec4(v->thicknessFactor, distance, v->dispersion, 0.0f);
    b.attenuationColor = glm::vec4(v->attenuationColor, 1.0f);
  }
  const auto slots = m.slots();
  for (std::size_t i = 0; i < slots.size(); ++i) b.slots[i] = slotBlock(*slots[i]);
  return b;
}

void BufferTexture::upload(const std::vector<float>& values, GLenum internalFormat) {
  if (!buffer_) {
    buffer_ = GlBuffer::make();
    texture_ = GlTexture::make();
  }
  static const float kEmpty[4] = {0, 0, 0, 0};  // GL wants a non-empty store
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_.get());
  glBufferData(GL_TEXTURE_BUFFER,
               static_cast<GLsizeiptr>(values.empty() ? sizeof kEmpty : values.size() * sizeof(float)),
               values.empty() ? kEmpty : values.data(), GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture_.get());
  glTexBuffer(GL_TEXTURE_BUFFER, internalFormat, buffer_.get());
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

GpuScene::GpuScene(const Scene& scene) {
  meshes_.resize(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (const Primitive& p : scene.meshes[m].primitives) meshes_[m].push_back(upload(p));

  // Each texture in the spaces its slots read it in (one image may be sRGB colour in one material and
  // linear data in another).
  srgbTextures_.resize(scene.textures.size());
  linearTextures_.resize(scene.textures.size());
  const auto need = [&](const TextureRef& ref) {
    if (!ref.present() || static_cast<std::size_t>(ref.texture) >= scene.textures.size()) return;
    const Texture& t = scene.textures[static_cast<std::size_t>(ref.texture)];
    if (t.rgba.empty()) return;
    GlTexture& id =
        (ref.colorSpace == ColorSpace::Srgb ? srgbTextures_ : linearTextures_)[static_cast<std::size_t>(ref.texture)];
    if (!id) id = upload(t, ref.colorSpace);
  };
  for (const Material& m : scene.materials)
    for (const TextureRef* ref : m.slots()) need(*ref);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  white_ = GlTexture::make();
  glBindTexture(GL_TEXTURE_2D, white_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  std::vector<MaterialBlock> blocks;
  for (const Material& m : scene.materials) blocks.push_back(materialBlock(m));
  blocks.push_back(materialBlock(Material{}));  // glTF's default: white, metal 1, rough 1, opaque, single-sided
  for (const MaterialBlock& block : blocks) {
    materialBuffers_.push_back(GlBuffer::make());
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffers_.back().get());
    glBufferData(GL_UNIFORM_BUFFER, sizeof(MaterialBlock), &block, GL_STATIC_DRAW);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  uploadPose(scene, restPose(scene));
}

namespace {

// What GL holds of a primitive's positions (xyz per vertex) and triangle list: the draft's input.
std::vector<float> positionsOf(const GpuPrimitive& p) {
  std::vector<float> positions(static_cast<std::size_t>(p.vertexCount) * 3);
  glBindBuffer(GL_COPY_READ_BUFFER, p.vertexBuffer.get());  // POSITION at offset 0
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(positions.size() * sizeof(float)),
                     positions.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  return positions;
}

std::vector<std::uint32_t> trianglesOf(const GpuPrimitive& p) {
  std::vector<std::uint32_t> indices(static_cast<std::size_t>(p.count));
  if (!p.indexed) {  // its vertices in order
    std::iota(indices.begin(), indices.end(), 0u);
    return indices;
  }
  glBindBuffer(GL_COPY_READ_BUFFER, p.indexBuffer.get());  // not the element binding: that is the vertex array's
  glGetBufferSubData(GL_COPY_READ_BUFFER, 0, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                     indices.data());
  glBindBuffer(GL_COPY_READ_BUFFER, 0);
  return indices;
}

}  // namespace

void GpuScene::makeDrafts(const Scene& scene) {
  draftsMade_ = true;
  std::size_t drawn = 0;  // a mesh drawn by k nodes (or k instances) counts k times
  for (int n : scene.drawnNodes) {
    const Node& node = scene.nodes[static_cast<std::size_t>(n)];
    for (const GpuPrimitive& p : mesh(node.mesh))
      if (p.mode == GL_TRIANGLES)
        drawn += static_cast<std::size_t>(p.count) / 3 * std::max<std::size_t>(node.instances.size(), 1);
  }
  const double share = draftShare(drawn);
  if (share >= 1.0) return;
  for (std::vector<GpuPrimitive>& primitives : meshes_)
    for (GpuPrimitive& p : primitives) {
      if (p.mode != GL_TRIANGLES || p.vertexCount == 0 || p.positionComponents != 3) continue;
      const std::vector<std::uint32_t> indices = draftIndices(positionsOf(p), trianglesOf(p), share);
      if (indices.empty()) continue;
      // Not through the vertex array: its element buffer stays the full list (the draw binds the draft's).
      glBindVertexArray(0);
      p.draftIndexBuffer = GlBuffer::make();
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.draftIndexBuffer.get());
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                   indices.data(), GL_STATIC_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
      p.draftCount = static_cast<GLsizei>(indices.size());
    }
}

GLuint GpuScene::texture(int index, ColorSpace colorSpace) const {
  if (index < 0 || static_cast<std::size_t>(index) >= srgbTextures_.size()) return white_.get();
  const GlTexture& id =
      (colorSpace == ColorSpace::Srgb ? srgbTextures_ : linearTextures_)[static_cast<std::size_t>(index)];
  return id ? id.get() : white_.get();
}

GLuint GpuScene::materialBuffer(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) + 1 >= materialBuffers_.size()) return materialBuffers_.back().get();
  return materialBuffers_[static_cast<std::size_t>(index)].get();
}

void GpuScene::uploadPose(const Scene& scene, const Pose& pose) {
  // Per joint 8 texels: the joint matrix's columns, then those of its inverse transpose (for normals).
  std::vector<float> joints;
  jointOffsets_.assign(scene.skins.size(), 0);
  for (std::size_t s = 0; s < scene.skins.size() && s < pose.joints.size(); ++s) {
    jointOffsets_[s] = static_cast<int>(joints.size() / 4);
    for (const glm::mat4& j : pose.joints[s]) {
      const glm::mat4 normal(glm::transpose(glm::inverse(glm::mat3(j))));
      for (const glm::mat4* m : {&j, &normal})
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r) joints.push_back((*m)[c][r]);
    }
  }
  joints_.upload(joints, GL_RGBA32F);
  // Each drawn node's weights, as many as its mesh has targets (missing ones 0).
  std::vector<float> weights;
  weightOffsets_.assign(scene.nodes.size(), 0);
  for (int n : scene.drawnNodes) {
    const Node& node = scene.nodes[static_cast<std::size_t>(n)];
    std::size_t targets = 0;
    for (const Primitive& p : scene.meshes[static_cast<std::size_t>(node.mesh)].primitives)
      targets = std::max(targets, p.targets.size());
    if (targets == 0) continue;
    weightOffsets_[static_cast<std::size_t>(n)] = static_cast<int>(weights.size());
    const std::vector<float>* posed =
        static_cast<std::size_t>(n) < pose.weights.size() ? &pose.weights[static_cast<std::size_t>(n)] : nullptr;
    for (std::size_t t = 0; t < targets; ++t) weights.push_back(posed && t < posed->size() ? (*posed)[t] : 0.0f);
  }
  weights_.upload(weights, GL_R32F);
  if (pose.materials.empty() && !materialsAnimated_) return;
  const std::vector<Material>& materials = pose.materials.empty() ? scene.materials : pose.materials;
  for (std::size_t m = 0; m < materials.size() && m + 1 < materialBuffers_.size(); ++m) {
    const MaterialBlock block = materialBlock(materials[m]);
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffers_[m].get());
    glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof(MaterialBlock), &block);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  materialsAnimated_ = !pose.materials.empty();
}

}  // namespace quatview
