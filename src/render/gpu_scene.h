#pragma once
// A Scene's meshes and textures uploaded to GL buffers; internal to the renderer.
#include <vector>

#include <glad/gl.h>

#include "scene/scene.h"

namespace quatview {

struct GpuPrimitive {
  GLuint vertexArray = 0, vertexBuffer = 0, indexBuffer = 0;
  GLsizei count = 0;  // indices, or vertices when not indexed
  bool indexed = false;
  int material = -1;
};

class GpuScene {
 public:
  explicit GpuScene(const Scene& scene);  // the GL context must be current
  ~GpuScene();
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  const std::vector<GpuPrimitive>& mesh(int index) const { return meshes_[index]; }
  GLuint texture(int index) const;  // the scene texture, or the 1x1 white one for -1 / no image

 private:
  std::vector<std::vector<GpuPrimitive>> meshes_;
  std::vector<GLuint> textures_;  // 0 where the texture has no image
  GLuint white_ = 0;
};

}  // namespace quatview
