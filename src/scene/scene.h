#pragma once
// The engine-neutral asset: plain structs linked by index, validated, ready to upload. Nothing here
// knows about glTF or OpenGL; the loader (gltf_loader.h) is the only producer. What moves per frame
// (node transforms, world and joint matrices, morph weights) is a Pose (pose.h), computed from the
// asset and its animations; the asset itself never changes after loading.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/framing.h"

namespace quatview {

// ---- Images and materials ------------------------------------------------------------------------

// How a texture is filtered and wrapped (glTF 3.8.4). The defaults are what a file without a sampler
// gets: glTF leaves the filters to the implementation, and these are the Sample Viewer's.
enum class Filter : std::uint8_t { Nearest, Linear };
enum class Wrap : std::uint8_t { Repeat, ClampToEdge, MirroredRepeat };
struct Sampler {
  Filter magFilter = Filter::Linear;
  Filter minFilter = Filter::Linear;                 // within a mip level
  std::optional<Filter> mipFilter = Filter::Linear;  // between levels; none: the base level alone
  Wrap wrapS = Wrap::Repeat;
  Wrap wrapT = Wrap::Repeat;
};

// An RGBA8 image with its sampler, rows top first as glTF stores them. Its colour space is decided by
// the slot that uses it (TextureRef::colorSpace), not by the image.
struct Texture {
  std::string name;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // empty when the texture has no image quatview can decode
  Sampler sampler;
};

enum class ColorSpace : std::uint8_t { Srgb, Linear };

// KHR_texture_transform: uv' = T * R * S * uv (the extension's order; rotation counter-clockwise in
// uv space, radians).
struct TextureTransform {
  glm::vec2 offset{0.0f};
  float rotation = 0.0f;
  glm::vec2 scale{1.0f};
  bool identity() const { return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f); }
  glm::mat3 matrix() const;  // the 3x3 the extension defines (scene.cpp)
};

// One texture slot of a material.
struct TextureRef {
  int texture = -1;  // index into Scene::textures; -1 for none
  int texCoord = 0;  // which TEXCOORD_n set (after KHR_texture_transform's texCoord override)
  TextureTransform transform;
  ColorSpace colorSpace = ColorSpace::Linear;  // sRGB for base colour, emissive and specular colour
  bool present() const { return texture >= 0; }
};

enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };

// The texture slots of a material, in the order Material::slots() lists them (the renderer's slot
// array and texture units follow it; kTextureSlotInfo names them).
enum class TextureSlot : std::uint8_t {
  BaseColor,
  MetallicRoughness,
  Normal,
  Occlusion,
  Emissive,
  Specular,
  SpecularColor,
  Clearcoat,
  ClearcoatRoughness,
  ClearcoatNormal,
  SheenColor,
  SheenRoughness,
  Iridescence,
  IridescenceThickness,
  Anisotropy,
  SpecularGlossiness,
  DiffuseTransmission,
  DiffuseTransmissionColor,
  Transmission,
  Thickness,
};
inline constexpr int kTextureSlotCount = 20;

// The parts of a material the renderer compiles in only for the materials that have them (each is a
// shader variant bit): the core metallic-roughness material with KHR_materials_ior, _specular,
// _emissive_strength and _unlit, and each layer extension.
enum class MaterialFeature : std::uint8_t {
  Core,
  Clearcoat,
  Sheen,
  Iridescence,
  Anisotropy,
  SpecularGlossiness,
  DiffuseTransmission,
  Transmission,
  Volume,
};

// One row per slot: its name (the shaders' SLOT_ macro), the feature that reads it.
struct TextureSlotInfo {
  const char* name;
  TextureSlot slot;
  MaterialFeature feature;
};
inline constexpr TextureSlotInfo kTextureSlotInfo[kTextureSlotCount] = {
    {"base-color", TextureSlot::BaseColor, MaterialFeature::Core},
    {"metallic-roughness", TextureSlot::MetallicRoughness, MaterialFeature::Core},
    {"normal", TextureSlot::Normal, MaterialFeature::Core},
    {"occlusion", TextureSlot::Occlusion, MaterialFeature::Core},
    {"emissive", TextureSlot::Emissive, MaterialFeature::Core},
    {"specular", TextureSlot::Specular, MaterialFeature::Core},
    {"specular-color", TextureSlot::SpecularColor, MaterialFeature::Core},
    {"clearcoat", TextureSlot::Clearcoat, MaterialFeature::Clearcoat},
    {"clearcoat-roughness", TextureSlot::ClearcoatRoughness, MaterialFeature::Clearcoat},
    {"clearcoat-normal", TextureSlot::ClearcoatNormal, MaterialFeature::Clearcoat},
    {"sheen-color", TextureSlot::SheenColor, MaterialFeature::Sheen},
    {"sheen-roughness", TextureSlot::SheenRoughness, MaterialFeature::Sheen},
    {"iridescence", TextureSlot::Iridescence, MaterialFeature::Iridescence},
    {"iridescence-thickness", TextureSlot::IridescenceThickness, MaterialFeature::Iridescence},
    {"anisotropy", TextureSlot::Anisotropy, MaterialFeature::Anisotropy},
    {"specular-glossiness", TextureSlot::SpecularGlossiness, MaterialFeature::SpecularGlossiness},
    {"diffuse-transmission", TextureSlot::DiffuseTransmission, MaterialFeature::DiffuseTransmission},
    {"diffuse-transmission-color", TextureSlot::DiffuseTransmissionColor, MaterialFeature::DiffuseTransmission},
    {"transmission", TextureSlot::Transmission, MaterialFeature::Transmission},
    {"thickness", TextureSlot::Thickness, MaterialFeature::Volume},
};

// KHR_materials_clearcoat: a clear dielectric coat of IOR 1.5 over the material.
struct Clearcoat {
  float factor = 0.0f;
  TextureRef texture;  // R
  float roughnessFactor = 0.0f;
  TextureRef roughnessTexture;  // G
  TextureRef normalTexture;     // tangent space; none: the coat follows the geometric normal
  float normalScale = 1.0f;
};

// KHR_materials_sheen: the back-scattering of fibres ("Charlie" distribution) over the material.
struct Sheen {
  glm::vec3 colorFactor{0.0f};  // linear
  TextureRef colorTexture;      // sRGB, RGB
  float roughnessFactor = 0.0f;
  TextureRef roughnessTexture;  // A
};

// KHR_materials_iridescence: a thin film over the material (thicknesses in nanometres).
struct Iridescence {
  float factor = 0.0f;
  TextureRef texture;  // R
  float ior = 1.3f;
  float thicknessMinimum = 100.0f, thicknessMaximum = 400.0f;
  TextureRef thicknessTexture;  // G: from the minimum (0) to the maximum (1); none: the maximum
};

// KHR_materials_anisotropy: the specular lobe stretched along a direction in the tangent plane.
struct Anisotropy {
  float strength = 0.0f;
  float rotation = 0.0f;  // radians, counter-clockwise from the tangent
  TextureRef texture;     // RG: direction in [-1, 1] (tangent space), B: strength
};

// KHR_materials_pbrSpecularGlossiness: the base colour slot holds the diffuse colour and texture.
struct SpecularGlossiness {
  glm::vec3 specularFactor{1.0f};  // linear f0
  float glossinessFactor = 1.0f;
  TextureRef texture;  // sRGB RGB: specular; A (linear): glossiness
};

// KHR_materials_diffuse_transmission: of the light that enters the surface (not specularly reflected),
// the share `factor` leaves diffusely from the other side (Lambert), tinted by the colour; thin-walled.
struct DiffuseTransmission {
  float factor = 0.0f;
  TextureRef texture;           // A
  glm::vec3 colorFactor{1.0f};  // linear
  TextureRef colorTexture;      // sRGB, RGB
};

// KHR_materials_transmission: the share of the dielectric's light that passes through the surface (a
// specular BTDF tinted by the base colour) instead of being diffused.
struct Transmission {
  float factor = 0.0f;
  TextureRef texture;  // R
};

// KHR_materials_volume: the material is the boundary of a homogeneous medium. Without it (or with
// thickness 0) a transmissive surface is thin-walled. Also what KHR_materials_diffuse_transmission reads.
// `dispersion` (KHR_materials_dispersion) lives here because it acts only through the volume's
// refraction (the extension builds on KHR_materials_volume; a thin wall has no path to spread colours
// over), so a volume without it is dispersion 0 and nothing else need carry it.
struct Volume {
  float thicknessFactor = 0.0f;  // in the mesh's coordinates: scaled with its node
  TextureRef thicknessTexture;   // G
  float attenuationDistance = std::numeric_limits<float>::infinity();  // infinite: no attenuation
  glm::vec3 attenuationColor{1.0f};                                    // linear: what is left after the distance
  float dispersion = 0.0f;                                             // 20 / Abbe number; 0: one IOR for every colour
};

// Where a material's generated tangents come from: the TEXCOORD set of its normal texture, else of its
// clear-coat normal texture, else (anisotropy) of its anisotropy texture or 0; -1 when it reads no
// tangent frame. `withoutUv`: a primitive without that set still gets a frame (from its normals).
struct TangentSource {
  int set = -1;
  bool withoutUv = false;
};

// A glTF metallic-roughness material with the extensions quatview draws. Factors are linear. A layer
// extension is present exactly when the file gives it (a zero factor draws as no extension).
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  TextureRef baseColorTexture;  // sRGB
  float metallicFactor = 1.0f, roughnessFactor = 1.0f;
  TextureRef metallicRoughnessTexture;  // B = metal, G = roughness
  TextureRef normalTexture;             // tangent space
  float normalScale = 1.0f;
  TextureRef occlusionTexture;  // R; indirect light only
  float occlusionStrength = 1.0f;
  glm::vec3 emissiveFactor{0.0f};
  TextureRef emissiveTexture;     // sRGB
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
  bool unlit = false;             // KHR_materials_unlit
  float ior = 1.5f;               // KHR_materials_ior
  float specularFactor = 1.0f;    // KHR_materials_specular
  TextureRef specularTexture;     // A
  glm::vec3 specularColorFactor{1.0f};
  TextureRef specularColorTexture;  // sRGB, RGB
  std::optional<Clearcoat> clearcoat;
  std::optional<Sheen> sheen;
  std::optional<Iridescence> iridescence;
  std::optional<Anisotropy> anisotropy;
  std::optional<SpecularGlossiness> specularGlossiness;
  std::optional<DiffuseTransmission> diffuseTransmission;
  std::optional<Transmission> transmission;
  std::optional<Volume> volume;
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;

  bool has(MaterialFeature feature) const;  // Core always (scene.cpp)
  // Every texture slot, indexed by TextureSlot; an absent extension's slots are empty.
  std::array<const TextureRef*, kTextureSlotCount> slots() const;
  // The TEXCOORD set a primitive without TANGENT gets tangents generated along: the first texture that
  // needs a tangent frame (normal, then clear-coat normal); -1 when none does.
  TangentSource tangentSource() const;
};

// ---- Geometry ------------------------------------------------------------------------------------

// What a vertex stream carries: the glTF attribute semantics quatview reads.
enum class Attribute : std::uint8_t { Position, Normal, Tangent, Texcoord, Color, Joints, Weights };

// The component type a stream had in the file (its values are decoded to float either way; kept for
// `info` and for uploading as the file stored it). The glTF = OpenGL enum numbers.
enum class ComponentType : std::uint16_t {
  Byte = 5120,
  UnsignedByte = 5121,
  Short = 5122,
  UnsignedShort = 5123,
  UnsignedInt = 5125,
  Float = 5126
};

// One attribute of every vertex of a primitive, decoded to float: normalised integers mapped as glTF
// 3.11 says, other integers (KHR_mesh_quantization positions, JOINTS_n) as their values.
struct VertexStream {
  Attribute attribute = Attribute::Position;
  int set = 0;         // the n of TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n; 0 otherwise
  int components = 3;  // 1-4 floats per vertex
  ComponentType sourceType = ComponentType::Float;
  bool sourceNormalized = false;
  std::vector<float> values;  // vertexCount * components
  std::size_t vertexCount() const { return components ? values.size() / static_cast<std::size_t>(components) : 0; }
  glm::vec4 at(std::size_t vertex) const;  // missing components 0, alpha/w 1 (scene.cpp)
};

// How a primitive's vertices make shapes. Strips and fans of triangles are expanded to lists at load;
// the line kinds are kept (the GL enum numbers).
enum class PrimitiveMode : std::uint8_t { Points = 0, Lines = 1, LineLoop = 2, LineStrip = 3, Triangles = 4 };

// One morph target: per-vertex deltas, each empty or one per vertex of the primitive.
struct MorphTarget {
  std::vector<glm::vec3> position, normal, tangent;
};

// KHR_materials_variants: the material a primitive with `material` and `variantMaterials` is drawn
// with in `variant` (-1: no variant chosen; a variant it does not map keeps its own material).
int variantMaterial(int material, const std::vector<int>& variantMaterials, int variant);

// Every index is < vertexCount(); non-indexed when `indices` is empty. A triangle primitive always has
// a unit NORMAL stream (flat normals generated when the file has none) and, when its material has a
// normal texture, a TANGENT stream (xyz unit, w = +-1 handedness; generated from the UVs when missing).
struct Primitive {
  PrimitiveMode mode = PrimitiveMode::Triangles;
  std::vector<VertexStream> streams;  // POSITION first
  std::vector<std::uint32_t> indices;
  std::vector<MorphTarget> targets;
  int material = -1;  // index into Scene::materials, -1 for the glTF default material
  // KHR_materials_variants: per Scene::variants, the material drawn in that variant (-1: `material`);
  // empty when the file maps none for this primitive.
  std::vector<int> variantMaterials;
  std::size_t sourceVertexCount = 0;  // POSITION count in the file (before flat normals split vertices)

  int materialIn(int variant) const { return variantMaterial(material, variantMaterials, variant); }

  const VertexStream* find(Attribute attribute, int set = 0) const;  // nullptr when absent
  VertexStream* find(Attribute attribute, int set = 0);
  const VertexStream& positions() const { return streams.front(); }
  std::size_t vertexCount() const { return streams.empty() ? 0 : streams.front().vertexCount(); }
  std::size_t elementCount() const { return indices.empty() ? vertexCount() : indices.size(); }
  std::size_t triangleCount() const { return mode == PrimitiveMode::Triangles ? elementCount() / 3 : 0; }
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> weights;  // default morph weights, one per target (0 when the file gives none)
};

// ---- Nodes, skins, cameras, lights ---------------------------------------------------------------

// Translation, rotation, scale: what animations and instances move.
struct TRS {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit
  glm::vec3 scale{1.0f};
  glm::mat4 toMatrix() const;  // T * R * S (scene.cpp)
};

// A node's local transform, as the file gives it: TRS, or a matrix (which glTF never animates).
using Transform = std::variant<TRS, glm::mat4>;
glm::mat4 toMatrix(const Transform& transform);
// The TRS an animation writes into: a matrix node's becomes the identity TRS (glTF forbids animating one).
TRS& animatedTrs(Transform& transform);

// EXT_mesh_gpu_instancing: a custom per-instance attribute ("_ID", "_COLOR", ...), kept for `info` and
// callers, not drawn.
struct InstanceAttribute {
  std::string name;
  int components = 1;
  std::vector<float> values;  // instance count * components, normalised integers mapped as glTF 3.11 says
};

struct Node {
  std::string name;
  Transform rest;  // the file's transform
  // EXT_mesh_gpu_instancing: the mesh is drawn once per instance at world * instance; empty: once at
  // world. Never animated.
  std::vector<TRS> instances;
  std::vector<InstanceAttribute> instanceAttributes;
  int mesh = -1;               // index into Scene::meshes
  int skin = -1;               // index into Scene::skins (only with a mesh)
  int camera = -1;             // index into Scene::cameras
  int light = -1;              // index into Scene::lights (KHR_lights_punctual)
  std::vector<float> weights;  // the node's morph weights, overriding the mesh's; empty for none
  std::vector<int> children;
  int parent = -1;  // -1 for a root
};

// How many times `primitive` of `node` is drawn: once per instance of an instanced node, except a
// skinned primitive (JOINTS_0 and WEIGHTS_0 with the node's skin), which follows its joints once.
std::size_t drawnCopies(const Node& node, const Primitive& primitive);

struct Skin {
  std::string name;
  std::vector<int> joints;                     // node indices
  std::vector<glm::mat4> inverseBindMatrices;  // one per joint (identity when the file has none)
  int skeleton = -1;
};

// A camera of the file (glTF 3.10). Looks down its node's -Z with +Y up.
struct SceneCamera {
  std::string name;
  Projection projection = Projection::Perspective;
  float yfov = 0.8f;               // perspective, radians
  float aspectRatio = 0.0f;        // perspective; 0 = the image's
  float xmag = 1.0f, ymag = 1.0f;  // orthographic half extents
  float znear = 0.01f;
  float zfar = 0.0f;  // 0 = infinite (perspective only)
};

enum class LightType : std::uint8_t { Directional, Point, Spot };

// KHR_lights_punctual: shines down its node's -Z (directional and spot).
struct Light {
  std::string name;
  LightType type = LightType::Directional;
  glm::vec3 color{1.0f};                                       // linear
  float intensity = 1.0f;                                      // lux (directional) or candela
  float range = 0.0f;                                          // 0 = infinite
  float innerConeAngle = 0.0f, outerConeAngle = 0.785398163f;  // spot, radians
};

// ---- Animation -----------------------------------------------------------------------------------

// (core/keyframes.h has its own Interpolation, of a keyframe track: slerp or squad.)
enum class SamplerInterpolation : std::uint8_t { Step, Linear, CubicSpline };
// Pointer: a KHR_animation_pointer channel to a material, light or camera property (a pointer to a node's
// translation, rotation, scale or weights is a channel of that path).
enum class AnimationPath : std::uint8_t { Translation, Rotation, Scale, Weights, Pointer };

// The material, light and camera properties a pointer channel animates (animation_pointer.h's table).
enum class AnimationField : std::uint8_t {
  NodeTranslation,
  NodeRotation,
  NodeScale,
  NodeWeights,
  BaseColorFactor,
  MetallicFactor,
  RoughnessFactor,
  EmissiveFactor,
  AlphaCutoff,
  NormalScale,
  OcclusionStrength,
  EmissiveStrength,
  Ior,
  SpecularFactor,
  SpecularColorFactor,
  ClearcoatFactor,
  ClearcoatRoughnessFactor,
  ClearcoatNormalScale,
  SheenColorFactor,
  SheenRoughnessFactor,
  IridescenceFactor,
  IridescenceIor,
  IridescenceThicknessMinimum,
  IridescenceThicknessMaximum,
  AnisotropyStrength,
  AnisotropyRotation,
  TextureOffset,
  TextureRotation,
  TextureScale,
  LightColor,
  LightIntensity,
  LightRange,
  LightInnerConeAngle,
  LightOuterConeAngle,
  CameraYfov,
  CameraAspectRatio,
  CameraXmag,
  CameraYmag,
  CameraZnear,
  CameraZfar,
  DiffuseTransmissionFactor,
  DiffuseTransmissionColorFactor,
  TransmissionFactor,
  ThicknessFactor,
  AttenuationDistance,
  AttenuationColor,
  Dispersion,
};

// Key times and values decoded to float. A value is `components` floats (3 for T and S, 4 for a
// rotation stored x, y, z, w as glTF does, the morph target count for weights); CUBICSPLINE keeps three
// values per key, in-tangent, value, out-tangent, as the file does.
struct AnimationSampler {
  SamplerInterpolation interpolation = SamplerInterpolation::Linear;
  std::vector<float> times;   // strictly increasing, seconds
  std::vector<float> values;  // times.size() * components (* 3 for CUBICSPLINE)
  int components = 3;
};

struct AnimationChannel {
  int node = -1;
  AnimationPath path = AnimationPath::Translation;
  int sampler = -1;  // index into Animation::samplers
  // KHR_animation_pointer: the file's pointer (empty for a channel without one); for path Pointer the
  // field, the index of the material, light or camera, and the TextureSlot of a texture transform.
  std::string pointer;
  AnimationField field = AnimationField::NodeTranslation;
  int target = -1;
  int slot = -1;
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;
  std::vector<AnimationSampler> samplers;
  float start = 0.0f, end = 0.0f;  // the earliest and latest key time of its samplers
  float duration() const { return end - start; }
};

// ---- The asset -----------------------------------------------------------------------------------

// A glTF scene: its name and root nodes.
struct SceneRoots {
  std::string name;
  std::vector<int> roots;
};

// What a file holds beyond the drawn scene, for `quatview info`.
struct SceneStats {
  std::size_t skippedPrimitives = 0;  // not drawn: no POSITION
};

// KHR_materials_variants: a named choice of materials for the whole file (a product's colourway).
struct MaterialVariant {
  std::string name;
};

// An extension a file names, and whether quatview draws it.
struct ExtensionUse {
  std::string name;
  bool required = false;
  bool drawn = false;
  bool decoded = false;  // compressed data or images quatview decodes (Draco, meshopt, WebP)
};

struct Scene {
  std::string name;                // of the glTF scene drawn
  int sceneIndex = -1;             // which glTF scene, -1 when the file has none and all root nodes are drawn
  std::vector<SceneRoots> scenes;  // every scene of the file
  std::vector<Node> nodes;
  std::vector<int> roots;    // nodes of the drawn scene
  std::vector<Mesh> meshes;  // only meshes the drawn scene uses are read; the others are empty
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Skin> skins;
  std::vector<SceneCamera> cameras;
  std::vector<Light> lights;
  std::vector<Animation> animations;
  std::vector<ExtensionUse> extensions;
  std::vector<MaterialVariant> variants;  // KHR_materials_variants
  SceneStats stats;
  Framing framing;  // of the rest pose as drawn: poseFraming(restPose) (pose.h; animationFraming widens it)

  // Nodes of the drawn scene that carry a mesh, in traversal order; parents before children.
  std::vector<int> drawnNodes;
  // Every node of the drawn scene, parents before children (the order a pose is computed in).
  std::vector<int> traversal;
  // Counted once per drawn copy: per instance of an instanced node.
  std::size_t drawnVertexCount() const;
  std::size_t drawnTriangleCount() const;
  std::size_t instanceCount() const;  // instances of every drawn instanced node
};

// Frees what only the upload reads, for a scene that is drawn and will not be uploaded again (a lone
// `render`): the vertex streams' values, the indices, the morph targets' deltas (their count stays: a
// pose reads it) and the decoded texels. Nodes, materials, skins, animations and the framing stay. A
// 1M-triangle model then draws without its 28 MB of vertex data alive beside the GL copy.
void releaseUploadedData(Scene& scene);

}  // namespace quatview
