#include "render/shader_variants.h"

#include <chrono>

#include "render/gpu_blocks.h"
#include "render/shaders.h"

namespace quatview {
namespace {

void bindSampler(const ShaderProgram& program, const char* name, TextureUnit unit) {
  const GLint location = program.uniform(name);
  if (location >= 0) glUniform1i(location, static_cast<GLint>(unit));
}

}  // namespace

void bindProgramInterface(const ShaderProgram& program) {
  const auto bindBlock = [&](const char* name, GLuint binding) {
    const GLuint index = glGetUniformBlockIndex(program.id(), name);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program.id(), index, binding);
  };
  bindBlock("Frame", kFrameBlockBinding);
  bindBlock("Material", kMaterialBlockBinding);
  glUseProgram(program.id());
  const GLint slots = program.uniform("uSlotTexture");
  if (slots >= 0) {
    GLint units[kTextureSlotCount];
    for (std::size_t i = 0; i < kTextureSlotCount; ++i) units[i] = slotUnit(i);
    glUniform1iv(slots, kTextureSlotCount, units);
  }
  bindSampler(program, "uMorphDeltas", TextureUnit::MorphDeltas);
  bindSampler(program, "uMorphWeights", TextureUnit::MorphWeights);
  bindSampler(program, "uJoints", TextureUnit::Joints);
  bindSampler(program, "uEnvironment", TextureUnit::Environment);
  bindSampler(program, "uBrdfLut", TextureUnit::BrdfLut);
  bindSampler(program, "uSheenEnvironment", TextureUnit::SheenEnvironment);
  bindSampler(program, "uInstances", TextureUnit::Instances);
  bindSampler(program, "uTransmission", TextureUnit::Transmission);
  glUseProgram(0);
}

const MeshProgram& ShaderVariants::get(const VariantKey& key) {
  std::unique_ptr<MeshProgram>& slot = variants_[key.index()];
  if (slot) return *slot;
  const auto start = std::chrono::steady_clock::now();
  const std::string prelude = shaderPrelude(key) + shaders::kBlocksGlsl + shaders::kShadingGlsl;
  auto variant = std::make_unique<MeshProgram>();
  // Each layer file is one #ifdef: a variant without the layer compiles none of it.
  const std::string fragment = prelude + shaders::kMaterialGlsl + shaders::kClearcoatGlsl + shaders::kSheenGlsl +
                               shaders::kIridescenceGlsl + shaders::kAnisotropyGlsl + shaders::kVolumeGlsl +
                               shaders::kTransmissionGlsl + shaders::kDiffuseTransmissionGlsl + shaders::kMeshFrag;
  variant->program =
      std::make_unique<ShaderProgram>(prelude + shaders::kMeshVert, fragment, "mesh (" + key.name() + ")");
  const ShaderProgram& p = *variant->program;
  bindProgramInterface(p);
  variant->modelView = p.uniform("uModelView");
  variant->normalMatrix = p.uniform("uNormalMatrix");
  variant->world = p.uniform("uWorld");
  variant->hasNormals = p.uniform("uHasNormals");
  variant->hasTangents = p.uniform("uHasTangents");
  variant->morphTargetCount = p.uniform("uMorphTargetCount");
  variant->morphWeightOffset = p.uniform("uMorphWeightOffset");
  variant->jointOffset = p.uniform("uJointOffset");
  variant->instanceOffset = p.uniform("uInstanceOffset");
  variant->pickItem = p.uniform("uPickItem");
  stats_.programs += 1;
  stats_.milliseconds += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  slot = std::move(variant);
  return *slot;
}

}  // namespace quatview
