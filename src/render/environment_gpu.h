#pragma once
// The image-based light on the GPU: the GGX-prefiltered cube map (one mip level per roughness step) and
// the split-sum BRDF table, uploaded from what ibl/environment.h computes. Internal to the renderer.
#include <glad/gl.h>

#include "ibl/environment.h"

namespace quatview {

class EnvironmentTextures {
 public:
  EnvironmentTextures() = default;
  ~EnvironmentTextures();
  EnvironmentTextures(const EnvironmentTextures&) = delete;
  EnvironmentTextures& operator=(const EnvironmentTextures&) = delete;

  // Replaces the cube map; the table is computed the first time (it does not depend on the environment).
  void upload(const PrefilteredEnvironment& environment);
  GLuint cube() const { return cube_; }
  GLuint brdfTable() const { return table_; }
  int levels() const { return levels_; }

 private:
  GLuint cube_ = 0, table_ = 0;
  int levels_ = 0;
};

}  // namespace quatview
