#include "render/gpu_scene.h"

#include <algorithm>
#include <utility>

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

  glGenVertexArrays(1, &gpu.vertexArray);
  glBindVertexArray(gpu.vertexArray);
  glGenBuffers(1, &gpu.vertexBuffer);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertexBuffer);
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
    glGenBuffers(1, &gpu.indexBuffer);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indexBuffer);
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

bool usesMipmaps(int minFilter) { return minFilter != GL_NEAREST && minFilter != GL_LINEAR; }

GLuint upload(const Texture& t, ColorSpace colorSpace) {
  GLuint id = 0;
  glGenTextures(1, &id);
  glBindTexture(GL_TEXTURE_2D, id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // glTF's first row is the top (uv 0,0 at the top left); GL's first row is at t = 0, so uploading
  // top-first rows as they are matches glTF's uv convention with no flip.
  const GLint format = colorSpace == ColorSpace::Srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
  glTexImage2D(GL_TEXTURE_2D, 0, format, t.width, t.height, 0, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, t.sampler.magFilter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, t.sampler.minFilter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, t.sampler.wrapS);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t.sampler.wrapT);
  if (usesMipmaps(t.sampler.minFilter)) glGenerateMipmap(GL_TEXTURE_2D);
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
  const TextureRef* refs[kTextureSlotCount] = {&m.baseColorTexture,    &m.metallicRoughnessTexture, &m.normalTexture,
                                               &m.occlusionTexture,    &m.emissiveTexture,          &m.specularTexture,
                                               &m.specularColorTexture};
  for (int i = 0; i < kTextureSlotCount; ++i) b.slots[i] = slotBlock(*refs[i]);
  return b;
}

BufferTexture::~BufferTexture() { release(); }

BufferTexture::BufferTexture(BufferTexture&& other) noexcept
    : buffer_(std::exchange(other.buffer_, 0)), texture_(std::exchange(other.texture_, 0)) {}

BufferTexture& BufferTexture::operator=(BufferTexture&& other) noexcept {
  if (this != &other) {
    release();
    buffer_ = std::exchange(other.buffer_, 0);
    texture_ = std::exchange(other.texture_, 0);
  }
  return *this;
}

void BufferTexture::upload(const std::vector<float>& values, GLenum internalFormat) {
  if (!buffer_) {
    glGenBuffers(1, &buffer_);
    glGenTextures(1, &texture_);
  }
  static const float kEmpty[4] = {0, 0, 0, 0};  // GL wants a non-empty store
  glBindBuffer(GL_TEXTURE_BUFFER, buffer_);
  glBufferData(GL_TEXTURE_BUFFER,
               static_cast<GLsizeiptr>(values.empty() ? sizeof kEmpty : values.size() * sizeof(float)),
               values.empty() ? kEmpty : values.data(), GL_DYNAMIC_DRAW);
  glBindTexture(GL_TEXTURE_BUFFER, texture_);
  glTexBuffer(GL_TEXTURE_BUFFER, internalFormat, buffer_);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  glBindBuffer(GL_TEXTURE_BUFFER, 0);
}

void BufferTexture::release() {
  if (texture_) glDeleteTextures(1, &texture_);
  if (buffer_) glDeleteBuffers(1, &buffer_);
  texture_ = buffer_ = 0;
}

GpuScene::GpuScene(const Scene& scene) {
  meshes_.resize(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (const Primitive& p : scene.meshes[m].primitives) meshes_[m].push_back(upload(p));

  // Each texture in the spaces its slots read it in (one image may be sRGB colour in one material and
  // linear data in another).
  srgbTextures_.assign(scene.textures.size(), 0);
  linearTextures_.assign(scene.textures.size(), 0);
  const auto need = [&](const TextureRef& ref) {
    if (!ref.present() || static_cast<std::size_t>(ref.texture) >= scene.textures.size()) return;
    const Texture& t = scene.textures[static_cast<std::size_t>(ref.texture)];
    if (t.rgba.empty()) return;
    GLuint& id =
        (ref.colorSpace == ColorSpace::Srgb ? srgbTextures_ : linearTextures_)[static_cast<std::size_t>(ref.texture)];
    if (!id) id = upload(t, ref.colorSpace);
  };
  for (const Material& m : scene.materials)
    for (const TextureRef* ref : {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture,
                                  &m.occlusionTexture, &m.emissiveTexture, &m.specularTexture, &m.specularColorTexture})
      need(*ref);
  const std::uint8_t white[4] = {255, 255, 255, 255};
  glGenTextures(1, &white_);
  glBindTexture(GL_TEXTURE_2D, white_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

  std::vector<MaterialBlock> blocks;
  for (const Material& m : scene.materials) blocks.push_back(materialBlock(m));
  blocks.push_back(materialBlock(Material{}));  // glTF's default: white, metal 1, rough 1, opaque, single-sided
  materialBuffers_.resize(blocks.size());
  glGenBuffers(static_cast<GLsizei>(blocks.size()), materialBuffers_.data());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    glBindBuffer(GL_UNIFORM_BUFFER, materialBuffers_[i]);
    glBufferData(GL_UNIFORM_BUFFER, sizeof(MaterialBlock), &blocks[i], GL_STATIC_DRAW);
  }
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  uploadPose(scene, restPose(scene));
}

GpuScene::~GpuScene() {
  for (const auto& mesh : meshes_)
    for (const GpuPrimitive& p : mesh) {
      glDeleteVertexArrays(1, &p.vertexArray);
      glDeleteBuffers(1, &p.vertexBuffer);
      if (p.indexBuffer) glDeleteBuffers(1, &p.indexBuffer);
      if (p.draftIndexBuffer) glDeleteBuffers(1, &p.draftIndexBuffer);
    }
  for (const std::vector<GLuint>* textures : {&srgbTextures_, &linearTextures_})
    for (GLuint t : *textures)
      if (t) glDeleteTextures(1, &t);
  glDeleteTextures(1, &white_);
  glDeleteBuffers(static_cast<GLsizei>(materialBuffers_.size()), materialBuffers_.data());
}

void GpuScene::uploadDrafts(const DraftIndices& drafts) {
  for (std::size_t m = 0; m < meshes_.size() && m < drafts.size(); ++m)
    for (std::size_t i = 0; i < meshes_[m].size() && i < drafts[m].size(); ++i) {
      const std::vector<std::uint32_t>& indices = drafts[m][i];
      GpuPrimitive& p = meshes_[m][i];
      if (indices.empty() || p.draftIndexBuffer) continue;
      // Not through the vertex array: its element buffer stays the full list (the draw binds the draft's).
      glBindVertexArray(0);
      glGenBuffers(1, &p.draftIndexBuffer);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.draftIndexBuffer);
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
                   indices.data(), GL_STATIC_DRAW);
      glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
      p.draftCount = static_cast<GLsizei>(indices.size());
    }
  draftsUploaded_ = true;
}

GLuint GpuScene::texture(int index, ColorSpace colorSpace) const {
  if (index < 0 || static_cast<std::size_t>(index) >= srgbTextures_.size()) return white_;
  const GLuint id = (colorSpace == ColorSpace::Srgb ? srgbTextures_ : linearTextures_)[static_cast<std::size_t>(index)];
  return id ? id : white_;
}

GLuint GpuScene::materialBuffer(int index) const {
  if (index < 0 || static_cast<std::size_t>(index) + 1 >= materialBuffers_.size()) return materialBuffers_.back();
  return materialBuffers_[static_cast<std::size_t>(index)];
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
}

}  // namespace quatview
