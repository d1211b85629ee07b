#pragma once
// A Scene uploaded to GL: per primitive a vertex array whose streams sit at the fixed attribute
// locations (shader_interface.h), its indices and its morph-target deltas; each texture in the colour
// spaces its slots read it in; one uniform block per material; and the pose's joint matrices and morph
// weights as buffer textures. Internal to the renderer.
#include <cstdint>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "render/draft_mesh.h"
#include "render/gpu_blocks.h"
#include "scene/pose.h"
#include "scene/scene.h"

namespace quatview {

// A buffer object seen by the shaders as a samplerBuffer of RGBA32F or R32F texels.
class BufferTexture {
 public:
  BufferTexture() = default;
  ~BufferTexture();
  BufferTexture(const BufferTexture&) = delete;
  BufferTexture& operator=(const BufferTexture&) = delete;
  BufferTexture(BufferTexture&& other) noexcept;
  BufferTexture& operator=(BufferTexture&& other) noexcept;

  void upload(const std::vector<float>& values, GLenum internalFormat);  // GL_RGBA32F or GL_R32F
  GLuint texture() const { return texture_; }

 private:
  void release();
  GLuint buffer_ = 0, texture_ = 0;
};

struct GpuPrimitive {
  GLuint vertexArray = 0, vertexBuffer = 0, indexBuffer = 0;
  GLenum mode = GL_TRIANGLES;
  GLsizei count = 0;  // indices, or vertices when not indexed
  bool indexed = false;
  GLuint draftIndexBuffer = 0;  // the draft's coarser triangle list (draft_mesh.h), when it has one
  GLsizei draftCount = 0;
  int material = -1;
  unsigned presentLocations = 0;  // bit per AttributeLocation with a stream; the others get constants
  bool hasNormals = false, hasTangents = false, hasJoints = false;
  int morphTargets = 0;  // targets with deltas in `morphDeltas`
  BufferTexture morphDeltas;
  glm::vec3 center{0.0f};  // of the POSITION box, object space: where blending sorts it
};

class GpuScene {
 public:
  explicit GpuScene(const Scene& scene);  // the GL context must be current
  ~GpuScene();
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  const std::vector<GpuPrimitive>& mesh(int index) const { return meshes_[static_cast<std::size_t>(index)]; }
  // The texture in `colorSpace`, or the 1x1 white one for -1 / no image.
  GLuint texture(int index, ColorSpace colorSpace) const;
  // The uniform buffer of material `index` (-1: the glTF default material).
  GLuint materialBuffer(int index) const;

  // The draft index lists (draft_mesh.h), uploaded the first time a draft is drawn.
  void uploadDrafts(const DraftIndices& drafts);
  bool hasDrafts() const { return draftsUploaded_; }

  // Joint matrices and morph weights of `pose` into their buffer textures.
  void uploadPose(const Scene& scene, const Pose& pose);
  GLuint joints() const { return joints_.texture(); }
  GLuint weights() const { return weights_.texture(); }
  int jointOffset(int skin) const { return jointOffsets_[static_cast<std::size_t>(skin)]; }  // texels
  int weightOffset(int node) const { return weightOffsets_[static_cast<std::size_t>(node)]; }

 private:
  std::vector<std::vector<GpuPrimitive>> meshes_;
  std::vector<GLuint> srgbTextures_, linearTextures_;  // 0 where not used in that space or no image
  GLuint white_ = 0;
  std::vector<GLuint> materialBuffers_;  // one per material, then the default material's
  BufferTexture joints_, weights_;
  std::vector<int> jointOffsets_, weightOffsets_;
  bool draftsUploaded_ = false;
};

// The uniform block of a material (factors, the alpha mode, each slot's uv transform and set).
MaterialBlock materialBlock(const Material& material);

}  // namespace quatview
