#version 330 core
// Lit: base colour (factor x sRGB texture, both linear here) under a fixed view-space key light, a
// weak fill light and ambient, encoded to sRGB for the 8-bit target. The lights stay with the camera,
// so a turned model shows its faces in different brightness and its orientation reads at a glance.
// The other modes are for checking rotations from the pixels (docs/TESTING.md).
in vec3 vNormal;
in vec2 vTexcoord;
in vec3 vScenePosition;
in float vViewDepth;

uniform vec4 uBaseColorFactor;
uniform sampler2D uBaseColorTexture;  // a 1x1 white texture when the material has none
uniform int uAlphaMode;               // 0 opaque, 1 mask, 2 blend
uniform float uAlphaCutoff;
uniform int uShading;                 // 0 lit, 1 unlit, 2 normals, 3 silhouette, 4 coordinates
uniform vec3 uBoundsMin;              // the scene's rest-pose bounding box
uniform vec3 uBoundsInverseSize;      // 1 / (max - min), 0 along a flat axis

layout(location = 0) out vec4 fragColor;
layout(location = 1) out float fragViewDepth;  // only the measuring framebuffer has this target

const vec3 kKeyDirection = vec3(-0.4242641, 0.5656854, 0.7071068);  // towards the key light: upper left, front
const vec3 kFillDirection = vec3(0.5773503, -0.5773503, 0.5773503); // towards the fill light: lower right
const float kAmbient = 0.22;
const float kKey = 0.68;
const float kFill = 0.18;

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}

void main() {
  vec4 base = uBaseColorFactor * texture(uBaseColorTexture, vTexcoord);
  if (uAlphaMode == 1 && base.a < uAlphaCutoff) discard;
  fragViewDepth = vViewDepth;
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // only reached for double-sided materials: back faces are culled otherwise
  float alpha = uAlphaMode == 2 ? base.a : 1.0;
  if (uShading == 4) {
    fragColor = vec4((vScenePosition - uBoundsMin) * uBoundsInverseSize, 1.0);
  } else if (uShading == 3) {
    fragColor = vec4(1.0);
  } else if (uShading == 2) {
    fragColor = vec4(n * 0.5 + 0.5, 1.0);  // the view-space normal, unencoded
  } else if (uShading == 1) {
    fragColor = vec4(linearToSrgb(base.rgb), alpha);
  } else {
    float light = kAmbient + kKey * max(dot(n, kKeyDirection), 0.0) + kFill * max(dot(n, kFillDirection), 0.0);
    fragColor = vec4(linearToSrgb(base.rgb * light), alpha);
  }
}
