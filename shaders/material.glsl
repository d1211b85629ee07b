// The fragment shader's inputs: the varyings, the material's texture slots and what reads them, shared by
// mesh.frag and the layer extensions' files (clearcoat.glsl, sheen.glsl, iridescence.glsl,
// anisotropy.glsl, diffuse_transmission.glsl), which come between the two.
in vec3 vViewPosition;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
in vec4 vColor;
in vec3 vScenePosition;
in float vViewDepth;
#ifdef PICKING
in vec3 vModelPosition;
in vec3 vModelNormal;
flat in int vInstance;
#endif

uniform sampler2D uSlotTexture[SLOT_COUNT];  // a 1x1 white texture where the material has none
uniform samplerCube uEnvironment;
uniform sampler2D uBrdfLut;
uniform int uHasNormals;   // 0: points and lines without NORMAL, drawn unlit
uniform int uHasTangents;  // the primitive has a TANGENT stream

layout(location = 0) out vec4 fragColor;
layout(location = 1) out float fragViewDepth;  // only the measuring framebuffer has this target
#ifdef PICKING
// The picking target's (render_targets.h PickTarget): fragColor holds the scene position there.
layout(location = 2) out vec4 pickModelPosition;
layout(location = 3) out vec4 pickViewNormal;
layout(location = 4) out vec4 pickModelNormal;
layout(location = 5) out ivec4 pickIds;  // the draw item + 1, gl_PrimitiveID, the instance texel (-1 none), 1
uniform int uPickItem;
#endif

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

// The interpolated normal, facing the viewer: back faces are reached only for double-sided materials.
vec3 facingNormal() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  return n;
}

// Towards the eye.
vec3 viewDirection() { return orthographic != 0 ? vec3(0.0, 0.0, 1.0) : normalize(-vViewPosition); }

// The tangent frame at this fragment (t, b, ng), facing the viewer as facingNormal() does; t is only
// meaningful where the primitive has tangents (uHasTangents).
mat3 tangentFrame() {
  vec3 ng = normalize(vNormal);
  vec3 t = normalize(vTangent.xyz);
  vec3 b = cross(ng, t) * vTangent.w;
  if (!gl_FrontFacing) {
    ng = -ng;
    t = -t;
    b = -b;
  }
  return mat3(t, b, ng);
}

// A normal texture's texel mapped into the frame (glTF 3.9.3: scaled in x and y).
vec3 mappedNormal(mat3 frame, vec4 texel, float scale) {
  vec3 mapped = texel.rgb * 2.0 - 1.0;
  mapped *= vec3(scale, scale, 1.0);
  return normalize(frame * normalize(mapped));
}
