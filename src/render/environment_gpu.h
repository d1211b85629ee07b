#pragma once
// The image-based light on the GPU: the GGX-prefiltered cube map (one mip level per roughness step) and
// the split-sum BRDF table, uploaded from what ibl/environment.h computes. Internal to the renderer.
#include <glad/gl.h>

#include "ibl/environment.h"
#include "render/gl_object.h"

namespace quatview {

class EnvironmentTextures {
 public:
  // Replaces the cube map; the table is computed the first time (it does not depend on the environment).
  void upload(const PrefilteredEnvironment& environment);
  GLuint cube() const { return cube_.get(); }
  GLuint brdfTable() const { return table_.get(); }
  int levels() const { return levels_; }

 private:
  GlTexture cube_, table_;
  int levels_ = 0;
};

}  // namespace quatview
