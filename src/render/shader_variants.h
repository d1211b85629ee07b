#pragma once
// The mesh program's variants (shader_interface.h, VariantKey), compiled the first time a frame needs
// one and kept; each with its per-draw uniform locations looked up once, its samplers on their texture
// units and its blocks on their binding points. Internal to the renderer.
#include <memory>
#include <unordered_map>

#include <glad/gl.h>

#include "render/shader_interface.h"
#include "render/shader_program.h"

namespace quatview {

// A compiled variant and where its per-draw uniforms are (-1 where the variant has none).
struct MeshProgram {
  std::unique_ptr<ShaderProgram> program;
  GLint modelView = -1, normalMatrix = -1, world = -1, hasNormals = -1, hasTangents = -1;
  GLint morphTargetCount = -1, morphWeightOffset = -1, jointOffset = -1, instanceOffset = -1;
  GLint pickItem = -1;  // the picking variant's
};

// How many variants were compiled and how long that took (wall time, including the link).
struct CompileStats {
  int programs = 0;
  double milliseconds = 0;
};

class ShaderVariants {
 public:
  const MeshProgram& get(const VariantKey& key);  // the context must be current
  const CompileStats& stats() const { return stats_; }

 private:
  std::unordered_map<int, std::unique_ptr<MeshProgram>> variants_;  // by VariantKey::index()
  CompileStats stats_;
};

// Connects a program's uniform blocks to kFrameBlockBinding / kMaterialBlockBinding and its samplers to
// their TextureUnit (the names the shaders use).
void bindProgramInterface(const ShaderProgram& program);

}  // namespace quatview
