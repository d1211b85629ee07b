// Three shadings, one per kind of variant (shader_interface.h, VariantKey). MEASURING (shadeMeasuring):
// the modes for checking rotations from the pixels (docs/TESTING.md). DRAFT (shadeDraft): the window's
// drag-time picture of the lit mode. Otherwise (shadeLit): the glTF metallic-roughness material
// (Appendix B, with KHR_materials_ior / _specular / _emissive_strength / _unlit, and the layer
// extensions of the files between material.glsl and this one) under the image-based light and the
// punctual lights, exposed, tone mapped and sRGB encoded; or one of its inputs (the debug
// views). Without TEXTURES every slot holds the white texture, which samples to exactly 1, so the
// samples are left out; without LIGHTS the frame has no punctual light.
#ifdef MEASURING
vec4 shadeMeasuring() {
  vec3 n = facingNormal();
  if (shading == SHADING_COORDINATES) return vec4((vScenePosition - boundsMin.xyz) * boundsInverseSize.xyz, 1.0);
  if (shading == SHADING_SILHOUETTE) return vec4(1.0);
  return vec4(n * 0.5 + 0.5, 1.0);  // the view-space normal, unencoded
}

#elif defined(DRAFT)
// While the pointer moves the view: the base colour under the image light's diffuse part (its 9 SH
// terms) and one lookup of its prefiltered specular, weighted by Schlick's Fresnel at n.v with the
// roughness term of iblFresnel, plus the punctual lights' diffuse part; the material's factors without
// its other textures, no normal map, no split-sum table. Exposed and tone mapped as the full frame, so
// the two differ in the highlights, not in brightness. Linear radiance.
vec3 shadeDraft(vec4 base) {
  if (unlit != 0) return base.rgb;
  if (uHasNormals == 0) return emissive.rgb + base.rgb;  // as the full frame without normals
  vec3 n = facingNormal();
  vec3 v = viewDirection();
  float grazing = 1.0 - clamp(dot(n, v), 0.0, 1.0);
  float grazing2 = grazing * grazing;
  vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
  vec3 fresnel = f0 + (max(vec3(1.0 - roughness), f0) - f0) * (grazing2 * grazing2 * grazing);
  vec3 color = vec3(0.0);
  if (environment != 0) {
    vec3 specularLight = textureLod(uEnvironment, reflect(-v, n), roughness * (environmentLevels - 1.0)).rgb;
    color = (1.0 - metallic) * (1.0 - fresnel) * irradianceAt(n) * base.rgb + fresnel * specularLight;
  }
#ifdef LIGHTS
  for (int i = 0; i < lightCount; ++i) {  // the Lambert lobe alone
    LightSample light = punctualLight(i, vViewPosition);
    color += light.intensity * clamp(dot(n, light.l), 0.0, 1.0) * base.rgb / kPi;
  }
#endif
  return color + emissive.rgb;
}

#else
// The material's inputs at this fragment, from its factors and textures.
struct Surface {
  vec4 base;
  vec3 emissive;
  float perceptualRoughness;
  float metal;
  float occlusion;  // of indirect light
#ifdef SPECULAR_GLOSSINESS
  vec3 f0;  // the specular colour
#endif
#ifdef CLEARCOAT
  Coat coat;
#endif
#ifdef ANISOTROPY
  Anisotropic anisotropic;
#endif
#ifdef SHEEN
  SheenLayer sheen;  // filled in shadeLit
#endif
#ifdef IRIDESCENCE
  Iridescence iridescence;
#endif
#ifdef DIFFUSE_TRANSMISSION
  DiffuseTransmission diffuseTransmission;
#endif
#ifdef TRANSMISSION
  float transmission;  // the dielectric diffuse lobe's share that is transmitted instead
#endif
};

#ifdef DEBUG_VIEWS  // without, the mode is Lit
// Whether the mode shows one input of the material instead of the lit picture, and then what (`color`):
// the inputs known before the surface is read, then those of the surface.
bool baseDebugView(vec4 base, float alpha, out vec4 color) {
  color = vec4(0.0);
  if (shading == SHADING_UNLIT || shading == SHADING_BASE_COLOR) color = vec4(linearToSrgb(base.rgb), alpha);
  else if (shading == SHADING_ALPHA) color = vec4(vec3(base.a), 1.0);
  else if (shading == SHADING_TEXCOORD0 || shading == SHADING_TEXCOORD1)
    color = vec4(fract(shading == SHADING_TEXCOORD0 ? vTexcoord0 : vTexcoord1), 0.0, 1.0);
  else return false;
  return true;
}

bool surfaceDebugView(Surface s, out vec4 color) {
  color = vec4(0.0);
  if (shading == SHADING_EMISSIVE) color = vec4(linearToSrgb(s.emissive), 1.0);
  else if (shading == SHADING_METALLIC) color = vec4(vec3(s.metal), 1.0);
  else if (shading == SHADING_ROUGHNESS) color = vec4(vec3(s.perceptualRoughness), 1.0);
  else if (shading == SHADING_OCCLUSION) color = vec4(vec3(s.occlusion), 1.0);
  else return false;
  return true;
}
#endif

Surface surfaceOf(vec4 base) {
  Surface s;
  s.base = base;
  s.emissive = emissive.rgb * SAMPLE_SLOT(SLOT_EMISSIVE).rgb;
  vec4 metalRough = SAMPLE_SLOT(SLOT_METALLIC_ROUGHNESS);
  s.perceptualRoughness = clamp(roughness * metalRough.g, 0.0, 1.0);
  s.metal = clamp(metallic * metalRough.b, 0.0, 1.0);
  s.occlusion = hasSlot(SLOT_OCCLUSION) ? 1.0 + occlusionStrength * (SAMPLE_SLOT(SLOT_OCCLUSION).r - 1.0) : 1.0;
#ifdef SPECULAR_GLOSSINESS
  // KHR_materials_pbrSpecularGlossiness's BRDF inputs: f0 = specular, roughness = 1 - glossiness, no
  // metal, and c_diff = diffuse (1 - max(specular)) in the base colour's place.
  vec4 specularGloss = specularGlossiness * SAMPLE_SLOT(SLOT_SPECULAR_GLOSSINESS);
  s.f0 = specularGloss.rgb;
  s.perceptualRoughness = clamp(1.0 - specularGloss.a, 0.0, 1.0);
  s.metal = 0.0;
  s.base.rgb *= 1.0 - max(s.f0.r, max(s.f0.g, s.f0.b));
#endif
#ifdef TRANSMISSION
  s.transmission = transmissionOf();
#endif
  return s;
}

// The shading normal: the geometric one, and with a normal texture and tangents the mapped one.
vec3 shadingNormal(mat3 frame) {
  vec3 n = frame[2];
#ifdef TEXTURES  // without, the material has no normal texture: the tangents are not read
  if (hasSlot(SLOT_NORMAL) && uHasTangents != 0) n = mappedNormal(frame, SAMPLE_SLOT(SLOT_NORMAL), normalScale);
#endif
  return n;
}

// The image-based light reflected towards v (Appendix B integrated over the environment).
vec3 imageRadiance(Surface s, Brdf brdf, vec3 n, vec3 v, float NdotV) {
  vec3 fab3 = texture(uBrdfLut, clamp(vec2(NdotV, s.perceptualRoughness), 0.0, 1.0)).rgb;
  vec2 fab = fab3.xy;
  vec3 diffuseLight = irradianceAt(n) * s.base.rgb;
#ifdef DIFFUSE_TRANSMISSION
  diffuseLight = diffuseThroughImage(s.diffuseTransmission, diffuseLight, n);
#endif
#ifdef TRANSMISSION
  diffuseLight *= 1.0 - s.transmission;  // the transmitted share: transmittedRadiance
#endif
  vec3 specularLight = textureLod(uEnvironment, reflect(-v, n), s.perceptualRoughness * (environmentLevels - 1.0)).rgb;
#ifdef ANISOTROPY
  specularLight = textureLod(uEnvironment, anisotropicReflection(s.anisotropic, n, v, s.perceptualRoughness),
                             s.perceptualRoughness * (environmentLevels - 1.0)).rgb;
#endif
  vec3 dielectric, metallicPart;
  if (energyCompensation != 0) {
    dielectric =
        mix(diffuseLight, specularLight, iblFresnel(fab, NdotV, s.perceptualRoughness, brdf.f0, brdf.specularWeight));
    metallicPart = iblFresnel(fab, NdotV, s.perceptualRoughness, s.base.rgb, 1.0) * specularLight;
  } else {
    // Specular F V D by the split sum (f0 A + f90 B); the diffuse lobe weighted by 1 - F averaged over
    // the cosine-weighted hemisphere, which for Schlick's F is f0 + (1 - f0) G(n.v) with G the table's
    // third channel (KHR_materials_specular: weighted by the specular factor and the largest f0 component).
    float f0Max = max(brdf.f0.r, max(brdf.f0.g, brdf.f0.b));
    float diffuseWeight = 1.0 - brdf.specularWeight * (f0Max + (1.0 - f0Max) * fab3.z);
    dielectric = diffuseLight * diffuseWeight + specularLight * brdf.specularWeight * (brdf.f0 * fab.x + fab.y);
    metallicPart = specularLight * (s.base.rgb * fab.x + fab.y);
  }
#ifdef IRIDESCENCE
  filmImageLight(s.iridescence, brdf.f0 * brdf.specularWeight, s.base.rgb, fab3, NdotV, diffuseLight, specularLight,
                 dielectric, metallicPart);
#endif
  vec3 material = mix(dielectric, metallicPart, s.metal);
#ifdef SHEEN
  material = sheenOverImage(s.sheen, material, n, v, NdotV);
#endif
  return material * s.occlusion;  // occlusion darkens indirect light only
}

// Appendix B's BRDF for one punctual light, times its illuminance and N.L: the dielectric and metal
// parts mixed by Fresnel and metal; the layer extensions over it.
vec3 punctualRadiance(Surface s, Brdf brdf, vec3 n, vec3 v, LightSample light) {
  vec3 l = light.l;
  float NdotL = clamp(dot(n, l), 0.0, 1.0);
  vec3 diffuse = light.intensity * NdotL * brdf.base / kPi;
#ifdef TRANSMISSION
  diffuse = mix(diffuse, light.intensity * brdf.base * punctualTransmission(n, v, l, brdf.alphaRoughness),
                s.transmission);
#endif
  vec3 h = normalize(l + v);
  float NdotH = clamp(dot(n, h), 0.0, 1.0);
  float VdotH = clamp(dot(v, h), 0.0, 1.0);
  float NdotV = clamp(dot(n, v), 0.0, 1.0);
#ifdef DIFFUSE_TRANSMISSION
  diffuseThroughPunctual(s.diffuseTransmission, n, v, light, diffuse, VdotH);
#endif
  vec3 specular = light.intensity * NdotL * visibilityGgx(NdotL, NdotV, brdf.alphaRoughness) *
                  distributionGgx(NdotH, brdf.alphaRoughness);
#ifdef ANISOTROPY
  specular = light.intensity * NdotL * anisotropicSpecular(s.anisotropic, brdf.alphaRoughness, n, v, l, h);
#endif
  vec3 f90 = vec3(brdf.specularWeight);
  vec3 dielectric = mix(diffuse, specular, fresnelSchlick(brdf.f0 * brdf.specularWeight, f90, VdotH));
  vec3 metallicPart = fresnelSchlick(brdf.base, vec3(1.0), VdotH) * specular;
#ifdef IRIDESCENCE
  filmPunctualLight(s.iridescence, brdf.f0 * brdf.specularWeight, brdf.base, VdotH, diffuse, specular, dielectric,
                    metallicPart);
#endif
  vec3 material = mix(dielectric, metallicPart, brdf.metal);
#ifdef SHEEN
  material = sheenOverPunctual(s.sheen, material, n, v, light);
#endif
  return material;
}

#ifdef TRANSMISSION
// The light through the surface (transmission.glsl) in the dielectric's Fresnel mix: weighted by 1 - F
// with F the split-sum Fresnel the image light gives the dielectric (so its diffuse and transmitted
// shares take the same weight), tinted by the base colour, occluded as the other indirect light.
vec3 transmittedRadiance(Surface s, Brdf brdf, vec3 n, vec3 v, float NdotV) {
  vec3 fab3 = texture(uBrdfLut, clamp(vec2(NdotV, s.perceptualRoughness), 0.0, 1.0)).rgb;
  vec3 fresnel = energyCompensation != 0
                     ? iblFresnel(fab3.xy, NdotV, s.perceptualRoughness, brdf.f0, brdf.specularWeight)
                     : brdf.specularWeight * (brdf.f0 * fab3.x + fab3.y);
  return s.transmission * (1.0 - s.metal) * (1.0 - fresnel) * s.base.rgb *
         transmittedLight(n, v, s.perceptualRoughness) * s.occlusion;
}
#endif

// The lit material's radiance towards the eye (linear).
vec3 litRadiance(Surface s, vec3 n) {
  if (unlit != 0) return s.base.rgb;
  if (uHasNormals == 0) return s.emissive + s.base.rgb;  // glTF 3.9.7: points and lines without normals
  // Dielectric f0 from the IOR, tinted and weighted by KHR_materials_specular.
  float f0Ior = pow((ior - 1.0) / (ior + 1.0), 2.0);
  Brdf brdf;
  brdf.base = s.base.rgb;
  brdf.metal = s.metal;
  brdf.alphaRoughness = s.perceptualRoughness * s.perceptualRoughness;
  brdf.f0 = min(vec3(f0Ior) * specularColor.rgb * SAMPLE_SLOT(SLOT_SPECULAR_COLOR).rgb, vec3(1.0));
  brdf.specularWeight = specularColor.a * SAMPLE_SLOT(SLOT_SPECULAR).a;
#ifdef SPECULAR_GLOSSINESS
  brdf.f0 = s.f0;  // in place of the IOR's and KHR_materials_specular's
  brdf.specularWeight = 1.0;
#endif
  vec3 v = viewDirection();
  float NdotV = clamp(dot(n, v), 0.0, 1.0);
  vec3 color = vec3(0.0);
  if (environment != 0) color += imageRadiance(s, brdf, n, v, NdotV);
#ifdef TRANSMISSION
  color += transmittedRadiance(s, brdf, n, v, NdotV);
#endif
#ifdef LIGHTS
  for (int i = 0; i < lightCount; ++i) color += punctualRadiance(s, brdf, n, v, punctualLight(i, vViewPosition));
#endif
  color += s.emissive;
#ifdef CLEARCOAT
  color = mix(color, coatRadiance(s.coat, v, s.occlusion), s.coat.weight);  // over all of it, emission too
#endif
  return color;
}

vec4 shadeLit(vec4 base, float alpha) {
  vec4 shown;
#ifdef DEBUG_VIEWS
  if (baseDebugView(base, alpha, shown)) return shown;
#endif
  Surface s = surfaceOf(base);
#ifdef DEBUG_VIEWS
  if (surfaceDebugView(s, shown)) return shown;
#endif
  mat3 frame = tangentFrame();
  vec3 n = shadingNormal(frame);
#ifdef ANISOTROPY
  s.anisotropic = anisotropicOf(frame, n);
#endif
#ifdef SHEEN
  s.sheen = sheenLayer();
#ifdef DEBUG_VIEWS
  if (sheenDebugView(s.sheen, shown)) return shown;
#endif
#endif
#ifdef IRIDESCENCE
  s.iridescence = iridescenceOf();
#ifdef DEBUG_VIEWS
  if (iridescenceDebugView(s.iridescence, shown)) return shown;
#endif
#endif
#ifdef DIFFUSE_TRANSMISSION
  s.diffuseTransmission = diffuseTransmissionOf();
#ifdef DEBUG_VIEWS
  if (diffuseTransmissionDebugView(s.diffuseTransmission, shown)) return shown;
#endif
#endif
#ifdef DEBUG_VIEWS
  if (shading == SHADING_SHADING_NORMAL) return vec4(n * 0.5 + 0.5, 1.0);
#ifdef TRANSMISSION
  if (transmissionDebugView(s.transmission, shown)) return shown;
#endif
#ifdef VOLUME
  if (volumeDebugView(mediumOf(), shown)) return shown;
#endif
#endif
#ifdef CLEARCOAT
  s.coat = coatOf(frame, viewDirection());
#ifdef DEBUG_VIEWS
  if (coatDebugView(s.coat, shown)) return shown;
#endif
#endif
#ifdef DEBUG_VIEWS
#ifdef ANISOTROPY
  if (anisotropyDebugView(s.anisotropic, shown)) return shown;
#endif
  // The layer extensions' views (each layer file's *DebugView above) show black where the material has
  // no such layer.
  if (shading >= SHADING_CLEARCOAT) return vec4(0.0, 0.0, 0.0, 1.0);
#endif
  return vec4(toDisplay(litRadiance(s, n)), alpha);
}
#endif

#ifdef PICKING
// What a pick reads at its pixel: where the surface is in the scene and in the mesh, its normal facing
// the viewer in view and mesh space (without a NORMAL stream, the triangle's own), and what was drawn.
void writePick() {
  fragColor = vec4(vScenePosition, 1.0);
  pickModelPosition = vec4(vModelPosition, 1.0);
  vec3 n = facingNormal();
  vec3 modelNormal = normalize(vModelNormal);
  if (!gl_FrontFacing) modelNormal = -modelNormal;
  if (uHasNormals == 0) {  // the flat normal, from the positions' derivatives across the pixel quad
    n = normalize(cross(dFdx(vViewPosition), dFdy(vViewPosition)));
    modelNormal = normalize(cross(dFdx(vModelPosition), dFdy(vModelPosition)));
    if (dot(n, viewDirection()) < 0.0) {
      n = -n;
      modelNormal = -modelNormal;
    }
  }
  pickViewNormal = vec4(n, 0.0);
  pickModelNormal = vec4(modelNormal, 0.0);
  pickIds = ivec4(uPickItem, gl_PrimitiveID, vInstance, 1);
}
#endif

void main() {
  vec4 base = baseColorFactor * SAMPLE_SLOT(SLOT_BASE_COLOR) * VERTEX_COLOR;
  if (alphaMode == ALPHA_MASK && base.a < alphaCutoff) discard;
  float alpha = alphaMode == ALPHA_BLEND ? base.a : 1.0;
#ifdef MEASURING
  fragViewDepth = vViewDepth;  // the linear depth target exists in the measuring pass alone
  fragColor = shadeMeasuring();
#ifdef PICKING
  writePick();
#endif
#elif defined(DRAFT)
  fragColor = vec4(toDisplay(shadeDraft(base)), alpha);
#else
  fragColor = shadeLit(base, alpha);
#endif
}
