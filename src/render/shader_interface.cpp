#include "render/shader_interface.h"

#include <cctype>
#include <initializer_list>
#include <string>
#include <utility>

#include "render/gpu_blocks.h"
#include "render/view_settings.h"

namespace quatview {
namespace {

std::string macroName(const char* prefix, const char* name) {
  std::string text = prefix;
  for (const char* c = name; *c; ++c)
    text += *c == '-' ? '_' : static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
  return text;
}

template <typename Enum>
void define(std::string& text, const std::string& name, Enum value) {
  text += "#define ";
  text += name;
  text += ' ';
  text += std::to_string(static_cast<int>(value));
  text += '\n';
}

}  // namespace

std::optional<AttributeLocation> attributeLocation(Attribute attribute, int set) {
  // The locations of an attribute's sets 0, 1, ...; a set past them has none.
  const auto ofSet = [set](std::initializer_list<AttributeLocation> sets) -> std::optional<AttributeLocation> {
    if (set < 0 || static_cast<std::size_t>(set) >= sets.size()) return std::nullopt;
    return sets.begin()[set];
  };
  switch (attribute) {
    case Attribute::Position: return AttributeLocation::Position;
    case Attribute::Normal: return AttributeLocation::Normal;
    case Attribute::Tangent: return AttributeLocation::Tangent;
    case Attribute::Texcoord: return ofSet({AttributeLocation::Texcoord0, AttributeLocation::Texcoord1});
    case Attribute::Color: return ofSet({AttributeLocation::Color0});
    case Attribute::Joints: return ofSet({AttributeLocation::Joints0, AttributeLocation::Joints1});
    case Attribute::Weights: return ofSet({AttributeLocation::Weights0, AttributeLocation::Weights1});
  }
  return std::nullopt;
}

std::string VariantKey::name() const {
  std::string text = measuring ? "measuring" : "lit";
  if (picking) text += "+picking";
  if (skinned) text += "+skinned";
  if (morphed) text += "+morphed";
  if (!textures) text += "-textures";
  if (!lights) text += "-lights";
  if (draft) text += "+draft";
  if (debugViews) text += "+debug";
  if (!colors) text += "-colors";
  if (instanced) text += "+instanced";
  for (const MaterialFeatureInfo& row : kMaterialFeatureInfo)
    if (has(row.feature)) text += std::string("+") + row.name;
  return text;
}

std::string shaderPrelude(const VariantKey& key) {
  std::string text = "#version 330 core\n";
  // SHADING_BASE_COLOR, TONEMAP_PBR_NEUTRAL: the command line's names as macro names.
  for (const EnumInfo<Shading>& row : kShadingInfo) define(text, macroName("SHADING_", row.name), row.value);
  for (const EnumInfo<ToneMap>& row : kToneMapInfo) define(text, macroName("TONEMAP_", row.name), row.value);
  for (const auto& [name, value] : std::initializer_list<std::pair<const char*, AlphaMode>>{
           {"ALPHA_OPAQUE", AlphaMode::Opaque}, {"ALPHA_MASK", AlphaMode::Mask}, {"ALPHA_BLEND", AlphaMode::Blend}})
    define(text, name, value);
  for (const auto& [name, value] :
       std::initializer_list<std::pair<const char*, LightType>>{{"LIGHT_DIRECTIONAL", LightType::Directional},
                                                                {"LIGHT_POINT", LightType::Point},
                                                                {"LIGHT_SPOT", LightType::Spot}})
    define(text, name, value);
  for (const auto& [name, value] : std::initializer_list<std::pair<const char*, AttributeLocation>>{
           {"ATTRIBUTE_POSITION", AttributeLocation::Position},
           {"ATTRIBUTE_NORMAL", AttributeLocation::Normal},
           {"ATTRIBUTE_TANGENT", AttributeLocation::Tangent},
           {"ATTRIBUTE_TEXCOORD0", AttributeLocation::Texcoord0},
           {"ATTRIBUTE_TEXCOORD1", AttributeLocation::Texcoord1},
           {"ATTRIBUTE_COLOR0", AttributeLocation::Color0},
           {"ATTRIBUTE_JOINTS0", AttributeLocation::Joints0},
           {"ATTRIBUTE_WEIGHTS0", AttributeLocation::Weights0},
           {"ATTRIBUTE_JOINTS1", AttributeLocation::Joints1},
           {"ATTRIBUTE_WEIGHTS1", AttributeLocation::Weights1}})
    define(text, name, value);
  for (const TextureSlotInfo& row : kTextureSlotInfo) define(text, macroName("SLOT_", row.name), row.slot);
  define(text, "SLOT_COUNT", kTextureSlotCount);
  define(text, "MAX_LIGHTS", kMaxLights);
  if (key.measuring) text += "#define MEASURING 1\n";
  if (key.picking) text += "#define PICKING 1\n";
  if (key.skinned) text += "#define SKINNED 1\n";
  if (key.morphed) text += "#define MORPHED 1\n";
  if (key.textures) text += "#define TEXTURES 1\n";
  if (key.lights) text += "#define LIGHTS 1\n";
  if (key.draft) text += "#define DRAFT 1\n";
  if (key.debugViews) text += "#define DEBUG_VIEWS 1\n";
  if (key.colors) text += "#define COLORS 1\n";
  if (key.instanced) {
    text += "#define INSTANCED 1\n";
    define(text, "INSTANCE_TEXELS", kInstanceTexels);
  }
  for (const MaterialFeatureInfo& row : kMaterialFeatureInfo)
    if (key.has(row.feature)) text += std::string("#define ") + row.macro + " 1\n";
  return text;
}

}  // namespace quatview
