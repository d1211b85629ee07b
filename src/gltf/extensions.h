#pragma once
// The glTF extensions quatview implements, one row each. The loader's rules (a file that requires any
// other is refused; one that only uses another is drawn without it, with a warning), `info`'s "drawn"
// and "decoded", and docs/CLI.md's list (quatview_option_docs update) all come from this table.
#include <string>

namespace quatview {

struct ExtensionInfo {
  const char* name;
  const char* what;      // for the docs: what quatview does with it
  bool decoded = false;  // compressed data or images quatview decodes (compressed_data.h)
};

inline constexpr ExtensionInfo kDrawnExtensions[] = {
    {"KHR_materials_anisotropy", "the specular lobe stretched along a direction (strength, rotation, texture)"},
    {"KHR_materials_clearcoat", "a clear coat of IOR 1.5 with its own roughness and normal texture"},
    {"KHR_materials_diffuse_transmission",
     "light through a thin surface's diffuse lobe (Lambert from behind, factor, colour, their textures)"},
    {"KHR_materials_dispersion", "the volume's refraction split into three IORs, one per colour channel"},
    {"KHR_materials_emissive_strength", "emission above 1"},
    {"KHR_materials_ior", "the dielectric's index of refraction"},
    {"KHR_materials_iridescence", "a thin film over the material (Belcour and Barla's thin-film Fresnel)"},
    {"KHR_materials_pbrSpecularGlossiness", "the archived specular-glossiness model, through the same BRDF"},
    {"KHR_materials_sheen", "the back-scattering of fibres (Charlie sheen) over the material"},
    {"KHR_materials_specular", "the dielectric's specular strength and colour"},
    {"KHR_materials_transmission",
     "light through the surface: the scene behind it refracted and blurred by roughness (a transmission pass)"},
    {"KHR_materials_unlit", "constant colour"},
    {"KHR_materials_variants", "named material variants (`--variant`, V in the window)"},
    {"KHR_materials_volume", "a transmissive material's thickness, refraction through it and Beer-Lambert attenuation"},
    {"KHR_mesh_quantization", "integer vertex attributes"},
    {"KHR_texture_transform", "offset, rotation, scale and texCoord of every texture slot"},
    {"KHR_lights_punctual", "directional, point and spot lights"},
    {"KHR_animation_pointer",
     "animated node transforms and weights, material factors and texture transforms, the drawn material "
     "extensions' factors, light colour, intensity, range and cone, camera fields of view and planes"},
    {"KHR_draco_mesh_compression", "Draco meshes, by Debian's libdraco", true},
    {"EXT_meshopt_compression",
     "meshoptimizer's vertex and index codecs and its OCTAHEDRAL, QUATERNION and EXPONENTIAL filters (the "
     "fallback buffer is never read)",
     true},
    {"EXT_mesh_gpu_instancing",
     "TRANSLATION, ROTATION and SCALE per instance, drawn as instanced draws (custom attributes kept, not drawn)"},
    {"EXT_texture_webp", "WebP images by libwebp, used in place of the texture's `source`", true},
};

const ExtensionInfo* drawnExtension(const std::string& name);  // nullptr when quatview does not implement it
inline bool isDrawnExtension(const std::string& name) { return drawnExtension(name) != nullptr; }
inline bool isDecodedExtension(const std::string& name) {
  const ExtensionInfo* e = drawnExtension(name);
  return e && e->decoded;
}

// docs/CLI.md's list: one "- `NAME`: what" line per row.
std::string drawnExtensionsMarkdown();
// `text` with its block between "<!-- drawn-extensions -->" and "<!-- /drawn-extensions -->" replaced by
// drawnExtensionsMarkdown(); std::invalid_argument when it has no such block.
std::string withDrawnExtensions(const std::string& text);

}  // namespace quatview
