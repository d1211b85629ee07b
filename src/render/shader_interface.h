#pragma once
// What the C++ side and the GLSL side share besides the uniform blocks (gpu_blocks.h): the vertex
// attribute locations, the texture units, and the numbers of the enums the shaders switch on. The GLSL
// never types these numbers: shaderPrelude() writes them as #defines from the C++ values and the
// renderer prepends them to every shader source. Internal to the renderer.
#include <cstddef>
#include <optional>
#include <string>

#include "scene/scene.h"

namespace quatview {

// Fixed vertex attribute locations: every primitive's streams go to these, whatever the file's order.
enum class AttributeLocation : unsigned {
  Position,
  Normal,
  Tangent,
  Texcoord0,
  Texcoord1,
  Color0,
  Joints0,
  Weights0,
  Joints1,
  Weights1,
};
inline constexpr unsigned kAttributeLocationCount = 10;

// Where a stream goes; nothing for the streams quatview does not draw (TEXCOORD_2, COLOR_1, ...).
std::optional<AttributeLocation> attributeLocation(Attribute attribute, int set);

// Texture units: the material's slots first (slotUnit), then the shared textures.
enum class TextureUnit : int {
  MorphDeltas = kTextureSlotCount,  // samplerBuffer: per target and vertex, the position, normal and tangent deltas
  MorphWeights,                     // samplerBuffer: the pose's weights of every drawn node
  Joints,                           // samplerBuffer: per joint, the joint matrix and its inverse transpose
  Environment,                      // samplerCube: the GGX-prefiltered environment, one mip level per roughness step
  BrdfLut,                          // sampler2D: the split-sum table (rgb) and the sheen's (a)
  SheenEnvironment,                 // samplerCube: the environment prefiltered with the sheen's Charlie distribution
  Instances,                        // samplerBuffer: per instance its model-view, normal and world matrices
  Transmission,  // sampler2D: the frame's opaque scene, linear radiance with coverage, mip-mapped (transmissive frames)
};

// EXT_mesh_gpu_instancing: texels per instance in TextureUnit::Instances, the model-view matrix's four
// columns, the normal matrix's three (w 0), the world matrix's four.
inline constexpr int kInstanceTexels = 11;

// The unit of a material's texture slot (Material::slots()[i] is slot i).
inline int slotUnit(std::size_t slot) { return static_cast<int>(slot); }

// What one compiled program can do (Filament-style material key): measuring or lit, whether the
// vertex shader skins and morphs, whether the fragment shader samples the material's textures, loops
// over punctual lights and has the debug views, and whether it shades a draft. Each costs tens of
// milliseconds to compile and as much again to JIT on llvmpipe, so only the keys a frame uses are
// compiled. A key without textures, lights, debug views or vertex colours draws the same bytes as one
// with them wherever it is chosen: its material has no texture slot, the frame has no punctual light,
// the mode is Lit, the primitive has no COLOR_0. Leaving them out is also what makes it cheaper to draw: the linker
// drops the varyings nothing reads (texture coordinates, tangents, colours), and llvmpipe's cost per triangle grows
// with its varyings.
struct VariantKey {
  bool measuring = false;
  bool skinned = false;
  bool morphed = false;
  bool textures = true;     // false: the material has no texture slot (no normal map, no uv read)
  bool lights = true;       // false: the frame has no punctual light (the image light alone)
  bool draft = false;       // the window's drag-time shading (FrameQuality::Draft; lit only, not `render`'s pixels)
  bool debugViews = false;  // a lit program for a mode other than Lit (unlit, the PBR inputs, the shading normal)
  bool colors = true;       // false: the primitive has no COLOR_0 (its constant 1 multiplies nothing)
  bool instanced = false;   // EXT_mesh_gpu_instancing: the matrices per instance from TextureUnit::Instances
  bool picking = false;     // with measuring: the pick pass's outputs as well (Renderer::pick)
  // The material's layer extensions (bit 1 << MaterialFeature; Core is never set): lit and debug-view
  // variants only, so a material without them compiles none of their code.
  unsigned features = 0;
  bool has(MaterialFeature feature) const { return (features >> static_cast<unsigned>(feature)) & 1u; }
  int index() const {
    return (measuring ? 1 : 0) | (skinned ? 2 : 0) | (morphed ? 4 : 0) | (textures ? 0 : 8) | (lights ? 0 : 16) |
           (draft ? 32 : 0) | (debugViews ? 64 : 0) | (colors ? 0 : 128) | (instanced ? 256 : 0) | (picking ? 512 : 0) |
           static_cast<int>(features << 10);
  }
  std::string name() const;
};

// The layer features with their variant's name and #define.
struct MaterialFeatureInfo {
  MaterialFeature feature;
  const char* name;
  const char* macro;
};
inline constexpr MaterialFeatureInfo kMaterialFeatureInfo[] = {
    {MaterialFeature::Clearcoat, "clearcoat", "CLEARCOAT"},
    {MaterialFeature::Sheen, "sheen", "SHEEN"},
    {MaterialFeature::Iridescence, "iridescence", "IRIDESCENCE"},
    {MaterialFeature::Anisotropy, "anisotropy", "ANISOTROPY"},
    {MaterialFeature::SpecularGlossiness, "specular-glossiness", "SPECULAR_GLOSSINESS"},
    {MaterialFeature::DiffuseTransmission, "diffuse-transmission", "DIFFUSE_TRANSMISSION"},
    {MaterialFeature::Transmission, "transmission", "TRANSMISSION"},
    {MaterialFeature::Volume, "volume", "VOLUME"},
};

// "#version 330 core" and the #defines of the shared names: SHADING_*, TONEMAP_*, ALPHA_*, LIGHT_*,
// ATTRIBUTE_*, SLOT_*, MAX_LIGHTS, and the variant's MEASURING / SKINNED / MORPHED / TEXTURES / LIGHTS /
// DRAFT / DEBUG_VIEWS / COLORS / INSTANCED and its features' macros.
std::string shaderPrelude(const VariantKey& key);

}  // namespace quatview
