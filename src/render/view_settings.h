#pragma once
// Everything that decides the picture besides the asset and its pose. Header-only plain types, so the
// command line and the viewer can hold them without linking the renderer.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/enum_info.h"
#include "core/framing.h"

namespace quatview {

// What the fragments show: the lit picture, one of the measuring modes (docs/TESTING.md), or one
// input of the lit picture (the Sample Viewer's debug views). The numbers reach GLSL as the
// generated constants of shaders.h (kShading...), never by hand.
enum class Shading : std::uint8_t {
  Lit,            // glTF PBR (Appendix B) under the image and punctual lights (the default)
  Unlit,          // base colour only
  Normals,        // the view-space geometric normal n as colour n * 0.5 + 0.5
  Silhouette,     // white where the model is
  Coordinates,    // the rest-pose scene position normalised to the framing box, alpha = coverage
  BaseColor,      // base colour factor x texture x COLOR_0, sRGB encoded
  Metallic,       // metallic as grey
  Roughness,      // roughness as grey
  Occlusion,      // the occlusion texture's value as grey
  Emissive,       // emissive factor x texture x strength, sRGB encoded
  ShadingNormal,  // the view-space normal after the normal map, n * 0.5 + 0.5
  Texcoord0,      // TEXCOORD_0 as red, green (fractional part)
  Texcoord1,      // TEXCOORD_1
  Alpha,          // the base colour's alpha as grey
  // The layer extensions' inputs (0, black, where the material has no such layer).
  ClearcoatFactor,           // KHR_materials_clearcoat factor x texture as grey
  ClearcoatRoughness,        // the coat's roughness as grey
  ClearcoatNormal,           // the view-space coat normal, n * 0.5 + 0.5
  SheenColor,                // KHR_materials_sheen colour x texture, sRGB encoded
  SheenRoughness,            // the sheen's roughness as grey
  Iridescence,               // KHR_materials_iridescence factor x texture as grey
  IridescenceThickness,      // the film's thickness from 0 (black) to 1200 nm (white)
  AnisotropyStrength,        // KHR_materials_anisotropy strength x texture as grey
  AnisotropyDirection,       // the anisotropy direction in the view plane, xy * 0.5 + 0.5 (blue 0)
  DiffuseTransmission,       // KHR_materials_diffuse_transmission factor x texture as grey
  DiffuseTransmissionColor,  // its colour factor x texture, sRGB encoded
  TransmissionFactor,        // KHR_materials_transmission factor x texture as grey
  Thickness,                 // KHR_materials_volume thickness factor x texture, 0 (black) to 1 mesh unit (white)
};

// How linear radiance becomes an 8-bit sRGB pixel, after exposure.
enum class ToneMap : std::uint8_t {
  PbrNeutral,  // Khronos PBR Neutral (the Sample Viewer's default)
  Aces,        // ACES filmic (Stephen Hill's fit, as the Sample Viewer's "ACES Hill")
  None,        // linear clamped to 1
};

// What is behind the model. None: nothing, an image with straight alpha = coverage (a thumbnail, an
// icon, a picture to composite); a window shows the colour instead.
enum class BackgroundKind : std::uint8_t { Color, Environment, None };

// The names the command line, the viewer and the docs give the values above.
inline constexpr EnumInfo<Shading> kShadingInfo[] = {
    {"lit", Shading::Lit, "glTF PBR under the image and punctual lights (the default)"},
    {"unlit", Shading::Unlit, "base colour only"},
    {"normals", Shading::Normals, "the view-space geometric normal as colour"},
    {"silhouette", Shading::Silhouette, "white where the model is"},
    {"coordinates", Shading::Coordinates, "the rest-pose position in the framing box (docs/TESTING.md)"},
    {"base-color", Shading::BaseColor, "base colour factor x texture x COLOR_0"},
    {"metallic", Shading::Metallic, "metallic as grey"},
    {"roughness", Shading::Roughness, "roughness as grey"},
    {"occlusion", Shading::Occlusion, "the occlusion texture as grey"},
    {"emissive", Shading::Emissive, "emissive factor x texture x strength"},
    {"shading-normal", Shading::ShadingNormal, "the view-space normal after the normal map"},
    {"texcoord0", Shading::Texcoord0, "TEXCOORD_0 as red, green"},
    {"texcoord1", Shading::Texcoord1, "TEXCOORD_1 as red, green"},
    {"alpha", Shading::Alpha, "the base colour's alpha as grey"},
    {"clearcoat", Shading::ClearcoatFactor, "KHR_materials_clearcoat factor x texture as grey"},
    {"clearcoat-roughness", Shading::ClearcoatRoughness, "the clear coat's roughness as grey"},
    {"clearcoat-normal", Shading::ClearcoatNormal, "the view-space clear-coat normal as colour"},
    {"sheen-color", Shading::SheenColor, "KHR_materials_sheen colour x texture"},
    {"sheen-roughness", Shading::SheenRoughness, "the sheen's roughness as grey"},
    {"iridescence", Shading::Iridescence, "KHR_materials_iridescence factor x texture as grey"},
    {"iridescence-thickness", Shading::IridescenceThickness, "the thin film's thickness, 0 to 1200 nm as grey"},
    {"anisotropy", Shading::AnisotropyStrength, "KHR_materials_anisotropy strength x texture as grey"},
    {"anisotropy-direction", Shading::AnisotropyDirection, "the anisotropy direction in the view plane as colour"},
    {"diffuse-transmission", Shading::DiffuseTransmission,
     "KHR_materials_diffuse_transmission factor x texture as grey"},
    {"diffuse-transmission-color", Shading::DiffuseTransmissionColor, "the diffuse transmission's colour x texture"},
    {"transmission", Shading::TransmissionFactor, "KHR_materials_transmission factor x texture as grey"},
    {"thickness", Shading::Thickness, "KHR_materials_volume thickness, 0 to 1 mesh unit as grey"},
};
inline constexpr EnumInfo<ToneMap> kToneMapInfo[] = {
    {"pbr-neutral", ToneMap::PbrNeutral, "Khronos PBR Neutral (the default, as the Sample Viewer)"},
    {"aces", ToneMap::Aces, "ACES filmic (Stephen Hill's fit)"},
    {"none", ToneMap::None, "linear, clamped to 1"},
};
// A colour background has no name: it is given as R,G,B.
inline constexpr EnumInfo<BackgroundKind> kBackgroundInfo[] = {
    {"environment", BackgroundKind::Environment, "the blurred environment"},
    {"none", BackgroundKind::None, "nothing: RGBA with alpha = coverage"},
};
// "orthographic" is another spelling of "ortho"; enumName gives the first.
inline constexpr EnumInfo<Projection> kProjectionInfo[] = {
    {"perspective", Projection::Perspective, "perspective (the default)"},
    {"ortho", Projection::Orthographic, "orthographic"},
    {"orthographic", Projection::Orthographic, "orthographic"},
};

struct ViewSettings {
  glm::quat orientation{1, 0, 0, 0};  // unit; turns the model about its bounding sphere centre
  Projection projection = Projection::Perspective;
  glm::vec3 background{0.16f, 0.17f, 0.19f};              // sRGB, 0-1
  BackgroundKind backgroundKind = BackgroundKind::Color;  // Environment: the blurred environment
  float zoom = 1.0f;                                      // > 0; 1 fits the bounding sphere (see frameSphere)
  glm::vec2 pan{0.0f};                                    // camera offset in its x/y plane, in bounding-sphere radii
  float fovY = kPerspectiveFovY;  // radians: the framing camera's vertical field of view in perspective
  Shading shading = Shading::Lit;
  int camera = -1;   // index into Scene::cameras to look through the file's camera; -1 the framing one
  int variant = -1;  // index into Scene::variants (KHR_materials_variants); -1 the primitives' own materials
  // The outline's view state (scene/node_visibility.h): nodes whose subtrees are not drawn, and the one
  // node whose subtree alone is drawn (-1 none). The framing, lights and cameras stay as they are.
  std::vector<int> hiddenNodes;
  int isolatedNode = -1;
  float exposure = 0.0f;  // EV: radiance x 2^exposure before tone mapping
  ToneMap toneMap = ToneMap::PbrNeutral;
  bool environmentLight = true;  // image-based light from the renderer's environment
  // Image light as the Khronos Sample Viewer draws it: the split sum with Fdez-Aguera's multiple-
  // scattering compensation and a roughness-dependent Fresnel (rough metals keep the energy the
  // single-scattering BRDF loses). false: the split sum of glTF Appendix B's BRDF alone, with the
  // dielectric's diffuse weighted by the exact hemispherical mean of 1 - F (the white-furnace proof).
  bool energyCompensation = true;
  float pointSize = 1.0f;  // pixels, for POINTS primitives
  // Drawn over the lit picture and the debug views (never the measuring modes): the ground grid under
  // the model (render/ground_grid.h), the contact shadow on that ground (render/ground_shadow.h) and
  // every triangle's edges.
  bool grid = false;
  bool shadow = false;
  bool wireframe = false;
  glm::vec3 up{0, 1, 0};  // the model's up axis in scene space (--up): the ground grid lies across it
  // The turn --up made (up = upTurn^-1 * +Y): the view presets and the orbit start from it. Not drawn.
  glm::quat upTurn{1, 0, 0, 0};
};

}  // namespace quatview
