// Materials: metallic-roughness with every texture slot, the material and texture extensions quatview
// draws, and KHR_materials_variants.
#include <cmath>
#include <limits>

#include <glm/gtc/type_ptr.hpp>

#include "gltf/gltf_builder.h"

namespace quatview {
namespace {

// Reads the members of an extension object. The pre-pass checked their types and ranges
// (kExtensionProperties in gltf_checks.cpp); a value of another type still fails here, by name, rather
// than reading as a number.
class ExtensionReader {
 public:
  ExtensionReader(const AccessorReader& reader, const tinygltf::Value& value, std::string where)
      : reader_(reader), value_(value), where_(std::move(where)) {}
  const std::string& where() const { return where_; }
  bool has(const char* key) const { return value_.IsObject() && value_.Has(key); }
  const tinygltf::Value& get(const char* key) const { return value_.Get(key); }

  float number(const char* key, float fallback) const {
    if (!has(key)) return fallback;
    const tinygltf::Value& v = value_.Get(key);
    if (!v.IsNumber()) reader_.fail(where_ + "." + key, "must be a number");
    return static_cast<float>(v.GetNumberAsDouble());
  }
  template <int N>
  glm::vec<N, float> numbers(const char* key, glm::vec<N, float> fallback) const {
    if (!has(key)) return fallback;
    const tinygltf::Value& v = value_.Get(key);
    const auto isNumber = [&](int i) { return v.Get(i).IsNumber(); };
    bool numbers = v.IsArray() && v.ArrayLen() == N;
    for (int i = 0; numbers && i < N; ++i) numbers = isNumber(i);
    if (!numbers) reader_.fail(where_ + "." + key, "must be " + std::to_string(N) + " numbers");
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) out[i] = static_cast<float>(v.Get(i).GetNumberAsDouble());
    return out;
  }
  // An index or a texCoord: the bounds keep the conversion to int defined.
  int integer(const char* key, int fallback, int min, int max) const {
    if (!has(key)) return fallback;
    const tinygltf::Value& v = value_.Get(key);
    const double d = v.IsNumber() ? v.GetNumberAsDouble() : std::nan("");
    if (!(d >= min && d <= max) || d != std::floor(d))
      reader_.fail(where_ + "." + key, "must be an integer from " + std::to_string(min) + " to " + std::to_string(max));
    return static_cast<int>(d);
  }

 private:
  const AccessorReader& reader_;
  const tinygltf::Value& value_;
  std::string where_;
};

const tinygltf::Value* extension(const tinygltf::ExtensionMap& extensions, const char* name) {
  const auto it = extensions.find(name);
  return it == extensions.end() ? nullptr : &it->second;
}

TextureRef textureRef(const BuildContext& ctx, const tinygltf::ExtensionMap& extensions, int texture, int texCoord,
                      ColorSpace space, const std::string& where) {
  TextureRef ref;
  ref.colorSpace = space;
  if (texture < 0) return ref;
  if (texture >= static_cast<int>(ctx.model.textures.size()))
    fail(ctx, where + ".index",
         "texture index " + std::to_string(texture) + " is out of range (the file has " +
             std::to_string(ctx.model.textures.size()) + " textures)");
  if (texCoord < 0) fail(ctx, where + ".texCoord", "must not be negative");
  ref.texture = texture;
  ref.texCoord = texCoord;
  if (const tinygltf::Value* t = extension(extensions, "KHR_texture_transform")) {
    const ExtensionReader e(ctx.accessors, *t, where + ".extensions.KHR_texture_transform");
    ref.transform.offset = e.numbers<2>("offset", glm::vec2(0.0f));
    ref.transform.rotation = e.number("rotation", 0.0f);
    ref.transform.scale = e.numbers<2>("scale", glm::vec2(1.0f));
    ref.texCoord = e.integer("texCoord", ref.texCoord, 0, 1 << 20);
  }
  return ref;
}

}  // namespace

Material buildMaterial(const BuildContext& ctx, int index) {
  const tinygltf::Material& source = ctx.model.materials[static_cast<std::size_t>(index)];
  const std::string where = indexed("materials", index);
  const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;
  const std::string pbrWhere = where + ".pbrMetallicRoughness";
  Material m;
  m.name = source.name;
  const auto finite = [&](const std::vector<double>& v, std::size_t n, const std::string& at) {
    if (v.size() != n) fail(ctx, at, "must be " + std::to_string(n) + " numbers");
    for (double d : v)
      if (!std::isfinite(d)) fail(ctx, at, "must be finite");
  };
  finite(pbr.baseColorFactor, 4, pbrWhere + ".baseColorFactor");
  m.baseColorFactor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
  m.baseColorTexture = textureRef(ctx, pbr.baseColorTexture.extensions, pbr.baseColorTexture.index,
                                  pbr.baseColorTexture.texCoord, ColorSpace::Srgb, pbrWhere + ".baseColorTexture");
  m.metallicFactor = static_cast<float>(pbr.metallicFactor);
  m.roughnessFactor = static_cast<float>(pbr.roughnessFactor);
  m.metallicRoughnessTexture =
      textureRef(ctx, pbr.metallicRoughnessTexture.extensions, pbr.metallicRoughnessTexture.index,
                 pbr.metallicRoughnessTexture.texCoord, ColorSpace::Linear, pbrWhere + ".metallicRoughnessTexture");
  m.normalTexture = textureRef(ctx, source.normalTexture.extensions, source.normalTexture.index,
                               source.normalTexture.texCoord, ColorSpace::Linear, where + ".normalTexture");
  m.normalScale = static_cast<float>(source.normalTexture.scale);
  m.occlusionTexture = textureRef(ctx, source.occlusionTexture.extensions, source.occlusionTexture.index,
                                  source.occlusionTexture.texCoord, ColorSpace::Linear, where + ".occlusionTexture");
  m.occlusionStrength = static_cast<float>(source.occlusionTexture.strength);
  finite(source.emissiveFactor, 3, where + ".emissiveFactor");
  m.emissiveFactor = glm::vec3(glm::make_vec3(source.emissiveFactor.data()));
  m.emissiveTexture = textureRef(ctx, source.emissiveTexture.extensions, source.emissiveTexture.index,
                                 source.emissiveTexture.texCoord, ColorSpace::Srgb, where + ".emissiveTexture");
  for (float f : {m.metallicFactor, m.roughnessFactor, m.normalScale, m.occlusionStrength})
    if (!std::isfinite(f)) fail(ctx, where, "a material factor is not finite");

  const std::string ext = where + ".extensions.";
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_emissive_strength"))
    m.emissiveStrength =
        ExtensionReader(ctx.accessors, *v, ext + "KHR_materials_emissive_strength").number("emissiveStrength", 1.0f);
  if (extension(source.extensions, "KHR_materials_unlit")) m.unlit = true;
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_ior"))
    m.ior = ExtensionReader(ctx.accessors, *v, ext + "KHR_materials_ior").number("ior", 1.5f);
  // A textureInfo inside an extension is a Value like the rest of the extension (gltf_document.h).
  const auto slot = [&](const ExtensionReader& e, const char* key, ColorSpace space, float* scale = nullptr) {
    if (!e.has(key)) return TextureRef{};
    const ExtensionReader t(ctx.accessors, e.get(key), e.where() + "." + key);
    tinygltf::ExtensionMap extensions;
    if (t.has("extensions") && t.get("extensions").IsObject())
      for (const std::string& name : t.get("extensions").Keys()) extensions[name] = t.get("extensions").Get(name);
    if (scale) *scale = t.number("scale", 1.0f);
    return textureRef(ctx, extensions, t.integer("index", -1, 0, 1 << 30), t.integer("texCoord", 0, 0, 1 << 20), space,
                      t.where());
  };
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_specular")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_specular");
    m.specularFactor = e.number("specularFactor", 1.0f);
    m.specularColorFactor = e.numbers<3>("specularColorFactor", glm::vec3(1.0f));
    m.specularTexture = slot(e, "specularTexture", ColorSpace::Linear);
    m.specularColorTexture = slot(e, "specularColorTexture", ColorSpace::Srgb);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_clearcoat")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_clearcoat");
    Clearcoat& c = m.clearcoat.emplace();
    c.factor = e.number("clearcoatFactor", 0.0f);
    c.texture = slot(e, "clearcoatTexture", ColorSpace::Linear);
    c.roughnessFactor = e.number("clearcoatRoughnessFactor", 0.0f);
    c.roughnessTexture = slot(e, "clearcoatRoughnessTexture", ColorSpace::Linear);
    c.normalTexture = slot(e, "clearcoatNormalTexture", ColorSpace::Linear, &c.normalScale);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_sheen")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_sheen");
    Sheen& sheen = m.sheen.emplace();
    sheen.colorFactor = e.numbers<3>("sheenColorFactor", glm::vec3(0.0f));
    sheen.colorTexture = slot(e, "sheenColorTexture", ColorSpace::Srgb);
    sheen.roughnessFactor = e.number("sheenRoughnessFactor", 0.0f);
    sheen.roughnessTexture = slot(e, "sheenRoughnessTexture", ColorSpace::Linear);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_iridescence")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_iridescence");
    Iridescence& film = m.iridescence.emplace();
    film.factor = e.number("iridescenceFactor", 0.0f);
    film.texture = slot(e, "iridescenceTexture", ColorSpace::Linear);
    film.ior = e.number("iridescenceIor", 1.3f);
    film.thicknessMinimum = e.number("iridescenceThicknessMinimum", 100.0f);
    film.thicknessMaximum = e.number("iridescenceThicknessMaximum", 400.0f);
    film.thicknessTexture = slot(e, "iridescenceThicknessTexture", ColorSpace::Linear);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_anisotropy")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_anisotropy");
    Anisotropy& a = m.anisotropy.emplace();
    a.strength = e.number("anisotropyStrength", 0.0f);
    a.rotation = e.number("anisotropyRotation", 0.0f);
    a.texture = slot(e, "anisotropyTexture", ColorSpace::Linear);
  }
  // Thin-walled here; with KHR_materials_volume its text asks for the volume's attenuation of the
  // transmitted light (drawn where the volume is). The pre-pass decided which materials are drawn
  // without it (a value its schema refuses, which the validator does not read; unlit or
  // specular-glossiness, which its text excludes) and warned of each.
  const tinygltf::Value* diffuse = extension(source.extensions, "KHR_materials_diffuse_transmission");
  if (diffuse && ctx.facts.drawsDiffuseTransmission(static_cast<std::size_t>(index))) {
    const ExtensionReader e(ctx.accessors, *diffuse, ext + "KHR_materials_diffuse_transmission");
    DiffuseTransmission& d = m.diffuseTransmission.emplace();
    d.factor = e.number("diffuseTransmissionFactor", 0.0f);
    d.texture = slot(e, "diffuseTransmissionTexture", ColorSpace::Linear);
    d.colorFactor = e.numbers<3>("diffuseTransmissionColorFactor", glm::vec3(1.0f));
    d.colorTexture = slot(e, "diffuseTransmissionColorTexture", ColorSpace::Srgb);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_transmission")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_transmission");
    Transmission& t = m.transmission.emplace();
    t.factor = e.number("transmissionFactor", 0.0f);
    t.texture = slot(e, "transmissionTexture", ColorSpace::Linear);
  }
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_volume")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_volume");
    Volume& volume = m.volume.emplace();
    volume.thicknessFactor = e.number("thicknessFactor", 0.0f);
    volume.thicknessTexture = slot(e, "thicknessTexture", ColorSpace::Linear);
    volume.attenuationDistance = e.number("attenuationDistance", std::numeric_limits<float>::infinity());
    // The pre-pass refused 0 and below; a positive number below float's range is 0 here all the same.
    if (volume.attenuationDistance <= 0.0f)
      fail(ctx, ext + "KHR_materials_volume.attenuationDistance", "must be greater than 0");
    volume.attenuationColor = e.numbers<3>("attenuationColor", glm::vec3(1.0f));
  }
  // Dispersion acts through the volume alone (gltf_checks warns when it comes without one).
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_dispersion")) {
    const float dispersion =
        ExtensionReader(ctx.accessors, *v, ext + "KHR_materials_dispersion").number("dispersion", 0.0f);
    if (m.volume) m.volume->dispersion = dispersion;
  }
  // The archived specular-glossiness model replaces pbrMetallicRoughness where it is drawn: its diffuse
  // colour takes the base colour's place.
  if (const tinygltf::Value* v = extension(source.extensions, "KHR_materials_pbrSpecularGlossiness")) {
    const ExtensionReader e(ctx.accessors, *v, ext + "KHR_materials_pbrSpecularGlossiness");
    SpecularGlossiness& sg = m.specularGlossiness.emplace();
    m.baseColorFactor = e.numbers<4>("diffuseFactor", glm::vec4(1.0f));
    m.baseColorTexture = slot(e, "diffuseTexture", ColorSpace::Srgb);
    m.metallicRoughnessTexture = TextureRef{};
    sg.specularFactor = e.numbers<3>("specularFactor", glm::vec3(1.0f));
    sg.glossinessFactor = e.number("glossinessFactor", 1.0f);
    sg.texture = slot(e, "specularGlossinessTexture", ColorSpace::Srgb);
    // No metal, roughness 1 - glossiness: what the draft shading and the factors' readers see (the lit
    // shader converts per texel).
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f - sg.glossinessFactor;
  }

  if (source.alphaMode == "MASK")
    m.alphaMode = AlphaMode::Mask;
  else if (source.alphaMode == "BLEND")
    m.alphaMode = AlphaMode::Blend;
  m.alphaCutoff = static_cast<float>(source.alphaCutoff);
  m.doubleSided = source.doubleSided;
  return m;
}

std::size_t variantCount(const BuildContext& ctx) {
  const auto it = ctx.model.extensions.find("KHR_materials_variants");
  if (it == ctx.model.extensions.end() || !it->second.IsObject() || !it->second.Has("variants")) return 0;
  return it->second.Get("variants").ArrayLen();
}

void buildVariants(const BuildContext& ctx, Scene& scene) {
  if (variantCount(ctx) == 0) return;
  const tinygltf::Value& variants = ctx.model.extensions.at("KHR_materials_variants").Get("variants");
  for (int v = 0; v < static_cast<int>(variants.ArrayLen()); ++v) {
    const tinygltf::Value& name = variants.Get(v).Get("name");
    scene.variants.push_back({name.IsString() ? name.Get<std::string>() : std::string()});
  }
}

}  // namespace quatview
