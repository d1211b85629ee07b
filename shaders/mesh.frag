// MEASURING: the modes for checking rotations from the pixels (docs/TESTING.md), computed exactly as
// they always were. DRAFT: the window's drag-time picture of the lit mode (below). Otherwise: the glTF
// metallic-roughness material (Appendix B, with KHR_materials_ior / _specular / _emissive_strength /
// _unlit) under the image-based light and the punctual lights, exposed, tone mapped and sRGB encoded;
// or one of its inputs (the debug views). Without TEXTURES every slot holds the white texture, which
// samples to exactly 1, so the samples are left out; without LIGHTS the frame has no punctual light.
in vec3 vViewPosition;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
in vec4 vColor;
in vec3 vScenePosition;
in float vViewDepth;

uniform sampler2D uSlotTexture[SLOT_COUNT];  // a 1x1 white texture where the material has none
uniform samplerCube uEnvironment;
uniform sampler2D uBrdfLut;
uniform int uHasNormals;   // 0: points and lines without NORMAL, drawn unlit
uniform int uHasTangents;  // the primitive has a TANGENT stream

layout(location = 0) out vec4 fragColor;
layout(location = 1) out float fragViewDepth;  // only the measuring framebuffer has this target

bool hasSlot(int slot) { return slots[slot].row1.w > 0.5; }

// The slot's TEXCOORD set through its KHR_texture_transform.
vec2 slotUv(int slot) {
  vec3 uv = vec3(slots[slot].row0.w < 0.5 ? vTexcoord0 : vTexcoord1, 1.0);
  return vec2(dot(slots[slot].row0.xyz, uv), dot(slots[slot].row1.xyz, uv));
}

#ifdef TEXTURES
#define SAMPLE_SLOT(slot) texture(uSlotTexture[slot], slotUv(slot))
#else
#define SAMPLE_SLOT(slot) vec4(1.0)
#endif

#ifdef COLORS
#define VERTEX_COLOR vColor
#else
#define VERTEX_COLOR vec4(1.0)  // no COLOR_0: the attribute's constant, and the varying is dropped
#endif

void main() {
  vec4 base = baseColorFactor * SAMPLE_SLOT(SLOT_BASE_COLOR) * VERTEX_COLOR;
  if (alphaMode == ALPHA_MASK && base.a < alphaCutoff) discard;
#ifdef MEASURING
  fragViewDepth = vViewDepth;  // the linear depth target exists in the measuring pass alone
#endif
  float alpha = alphaMode == ALPHA_BLEND ? base.a : 1.0;

#ifdef MEASURING
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // only reached for double-sided materials: back faces are culled otherwise
  if (shading == SHADING_COORDINATES) {
    fragColor = vec4((vScenePosition - boundsMin.xyz) * boundsInverseSize.xyz, 1.0);
  } else if (shading == SHADING_SILHOUETTE) {
    fragColor = vec4(1.0);
  } else {
    fragColor = vec4(n * 0.5 + 0.5, 1.0);  // the view-space normal, unencoded
  }
#elif defined(DRAFT)
  // While the pointer moves the view: the base colour under the image light's diffuse part (its 9 SH
  // terms) and one lookup of its prefiltered specular, weighted by Schlick's Fresnel at n.v with the
  // roughness term of iblFresnel, plus the punctual lights' diffuse part; the material's factors
  // without its other textures, no normal map, no split-sum table. Exposed and tone mapped as the full
  // frame, so the two differ in the highlights, not in brightness.
  vec3 color = unlit != 0 ? base.rgb : emissive.rgb + base.rgb;  // as the full frame without normals
  if (unlit == 0 && uHasNormals != 0) {
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;
    vec3 v = orthographic != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-vViewPosition);
    float grazing = 1.0 - clamp(dot(n, v), 0.0, 1.0);
    float grazing2 = grazing * grazing;
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
    vec3 fresnel = f0 + (max(vec3(1.0 - roughness), f0) - f0) * (grazing2 * grazing2 * grazing);
    color = vec3(0.0);
    if (environment != 0) {
      vec3 specularLight = textureLod(uEnvironment, reflect(-v, n), roughness * (environmentLevels - 1.0)).rgb;
      color = (1.0 - metallic) * (1.0 - fresnel) * irradianceAt(n) * base.rgb + fresnel * specularLight;
    }
#ifdef LIGHTS
    for (int i = 0; i < lightCount; ++i) {
      Light light = lights[i];
      int type = int(light.direction.w);
      vec3 pointToLight = type == LIGHT_DIRECTIONAL ? -light.direction.xyz : light.position.xyz - vViewPosition;
      vec3 intensity = light.color.rgb * clamp(dot(n, normalize(pointToLight)), 0.0, 1.0);
      if (type != LIGHT_DIRECTIONAL) intensity *= rangeAttenuation(light.position.w, length(pointToLight));
      if (type == LIGHT_SPOT) intensity *= spotAttenuation(pointToLight, light.direction.xyz, light.cone.x, light.cone.y);
      color += intensity * base.rgb / kPi;
    }
#endif
    color += emissive.rgb;
  }
  fragColor = vec4(toDisplay(color), alpha);
#else
#ifdef DEBUG_VIEWS
  if (shading == SHADING_UNLIT || shading == SHADING_BASE_COLOR) {
    fragColor = vec4(linearToSrgb(base.rgb), alpha);
    return;
  }
  if (shading == SHADING_ALPHA) {
    fragColor = vec4(vec3(base.a), 1.0);
    return;
  }
  if (shading == SHADING_TEXCOORD0 || shading == SHADING_TEXCOORD1) {
    fragColor = vec4(fract(shading == SHADING_TEXCOORD0 ? vTexcoord0 : vTexcoord1), 0.0, 1.0);
    return;
  }
#endif
  vec3 emissiveColor = emissive.rgb * SAMPLE_SLOT(SLOT_EMISSIVE).rgb;
#ifdef DEBUG_VIEWS
  if (shading == SHADING_EMISSIVE) {
    fragColor = vec4(linearToSrgb(emissiveColor), 1.0);
    return;
  }
#endif
  vec4 metalRough = SAMPLE_SLOT(SLOT_METALLIC_ROUGHNESS);
  float perceptualRoughness = clamp(roughness * metalRough.g, 0.0, 1.0);
  float metal = clamp(metallic * metalRough.b, 0.0, 1.0);
  float occlusion = hasSlot(SLOT_OCCLUSION) ? 1.0 + occlusionStrength * (SAMPLE_SLOT(SLOT_OCCLUSION).r - 1.0) : 1.0;
#ifdef DEBUG_VIEWS
  if (shading == SHADING_METALLIC || shading == SHADING_ROUGHNESS || shading == SHADING_OCCLUSION) {
    float value = shading == SHADING_METALLIC ? metal : shading == SHADING_ROUGHNESS ? perceptualRoughness : occlusion;
    fragColor = vec4(vec3(value), 1.0);
    return;
  }
#endif

  // The shading frame: the geometric normal, and with a normal texture and tangents the mapped one.
  vec3 ng = normalize(vNormal);
  vec3 t = normalize(vTangent.xyz);
  vec3 b = cross(ng, t) * vTangent.w;
  if (!gl_FrontFacing) {
    ng = -ng;
    t = -t;
    b = -b;
  }
  vec3 n = ng;
#ifdef TEXTURES  // without, the material has no normal texture: the tangents are not read
  if (hasSlot(SLOT_NORMAL) && uHasTangents != 0) {
    vec3 mapped = SAMPLE_SLOT(SLOT_NORMAL).rgb * 2.0 - 1.0;
    mapped *= vec3(normalScale, normalScale, 1.0);
    n = normalize(mat3(t, b, ng) * normalize(mapped));
  }
#endif
#ifdef DEBUG_VIEWS
  if (shading == SHADING_SHADING_NORMAL) {
    fragColor = vec4(n * 0.5 + 0.5, 1.0);
    return;
  }
#endif

  vec3 color;
  if (unlit != 0) {
    color = base.rgb;
  } else if (uHasNormals == 0) {
    color = emissiveColor + base.rgb;  // glTF 3.9.7: points and lines without normals
  } else {
    // Dielectric f0 from the IOR, tinted and weighted by KHR_materials_specular.
    float f0Ior = pow((ior - 1.0) / (ior + 1.0), 2.0);
    vec3 f0 = min(vec3(f0Ior) * specularColor.rgb * SAMPLE_SLOT(SLOT_SPECULAR_COLOR).rgb, vec3(1.0));
    float specularWeight = specularColor.a * SAMPLE_SLOT(SLOT_SPECULAR).a;
    vec3 f90 = vec3(specularWeight);
    float alphaRoughness = perceptualRoughness * perceptualRoughness;
    vec3 v = orthographic != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-vViewPosition);
    float NdotV = clamp(dot(n, v), 0.0, 1.0);

    color = vec3(0.0);
    if (environment != 0) {
      vec3 fab3 = texture(uBrdfLut, clamp(vec2(NdotV, perceptualRoughness), 0.0, 1.0)).rgb;
      vec2 fab = fab3.xy;
      vec3 diffuseLight = irradianceAt(n) * base.rgb;
      vec3 specularLight =
          textureLod(uEnvironment, reflect(-v, n), perceptualRoughness * (environmentLevels - 1.0)).rgb;
      vec3 dielectric, metallicPart;
      if (energyCompensation != 0) {
        dielectric = mix(diffuseLight, specularLight, iblFresnel(fab, NdotV, perceptualRoughness, f0, specularWeight));
        metallicPart = iblFresnel(fab, NdotV, perceptualRoughness, base.rgb, 1.0) * specularLight;
      } else {
        // Appendix B integrated over the environment: specular F V D by the split sum (f0 A + f90 B);
        // the diffuse lobe weighted by 1 - F averaged over the cosine-weighted hemisphere, which for
        // Schlick's F is f0 + (1 - f0) G(n.v) with G the table's third channel (KHR_materials_specular:
        // weighted by the specular factor and the largest f0 component).
        float f0Max = max(f0.r, max(f0.g, f0.b));
        float diffuseWeight = 1.0 - specularWeight * (f0Max + (1.0 - f0Max) * fab3.z);
        dielectric = diffuseLight * diffuseWeight + specularLight * specularWeight * (f0 * fab.x + fab.y);
        metallicPart = specularLight * (base.rgb * fab.x + fab.y);
      }
      color += mix(dielectric, metallicPart, metal) * occlusion;  // occlusion darkens indirect light only
    }
#ifdef LIGHTS
    for (int i = 0; i < lightCount; ++i) {
      Light light = lights[i];
      int type = int(light.direction.w);
      vec3 pointToLight = type == LIGHT_DIRECTIONAL ? -light.direction.xyz : light.position.xyz - vViewPosition;
      vec3 l = normalize(pointToLight);
      vec3 h = normalize(l + v);
      float NdotL = clamp(dot(n, l), 0.0, 1.0);
      float NdotH = clamp(dot(n, h), 0.0, 1.0);
      float VdotH = clamp(dot(v, h), 0.0, 1.0);
      vec3 intensity = light.color.rgb;
      if (type != LIGHT_DIRECTIONAL) intensity *= rangeAttenuation(light.position.w, length(pointToLight));
      if (type == LIGHT_SPOT) intensity *= spotAttenuation(pointToLight, light.direction.xyz, light.cone.x, light.cone.y);
      vec3 diffuse = intensity * NdotL * base.rgb / kPi;
      vec3 specular = intensity * NdotL * visibilityGgx(NdotL, NdotV, alphaRoughness) *
                      distributionGgx(NdotH, alphaRoughness);
      vec3 dielectric = mix(diffuse, specular, fresnelSchlick(f0 * specularWeight, f90, VdotH));
      vec3 metallicPart = fresnelSchlick(base.rgb, vec3(1.0), VdotH) * specular;
      color += mix(dielectric, metallicPart, metal);
    }
#endif
    color += emissiveColor;
  }
  fragColor = vec4(toDisplay(color), alpha);
#endif
}
