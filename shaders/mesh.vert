// One vertex: object space in; clip space, the view-space frame for lighting, the scene position for the
// coordinates mode and the linear depth out. MORPHED adds the pose's weighted target deltas (any number
// of targets, from a buffer texture indexed by gl_VertexID); SKINNED replaces the node's matrix by the
// weighted joint matrices (glTF 3.7.3: the skinned mesh's own node transform is ignored). INSTANCED
// (EXT_mesh_gpu_instancing) takes the three matrices per instance from a buffer texture instead of the
// uniforms, the same numbers the uniforms would hold for a node with the instance's transform.
layout(location = ATTRIBUTE_POSITION) in vec3 aPosition;
layout(location = ATTRIBUTE_NORMAL) in vec3 aNormal;
layout(location = ATTRIBUTE_TANGENT) in vec4 aTangent;
layout(location = ATTRIBUTE_TEXCOORD0) in vec2 aTexcoord0;
layout(location = ATTRIBUTE_TEXCOORD1) in vec2 aTexcoord1;
layout(location = ATTRIBUTE_COLOR0) in vec4 aColor0;
#ifdef SKINNED
layout(location = ATTRIBUTE_JOINTS0) in vec4 aJoints0;
layout(location = ATTRIBUTE_WEIGHTS0) in vec4 aWeights0;
layout(location = ATTRIBUTE_JOINTS1) in vec4 aJoints1;
layout(location = ATTRIBUTE_WEIGHTS1) in vec4 aWeights1;
#endif

// Unskinned: view x model x the node's world matrix. Skinned: view x model only (the joints carry the
// world).
uniform mat4 uModelView;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's upper 3x3
uniform mat4 uWorld;         // the node's posed world matrix (scene space, before the orientation)
#ifdef MORPHED
uniform samplerBuffer uMorphDeltas;   // per vertex and target: position, normal, tangent deltas
uniform samplerBuffer uMorphWeights;  // every drawn node's weights, this node's from uMorphWeightOffset
uniform int uMorphTargetCount;
uniform int uMorphWeightOffset;
#endif
#ifdef INSTANCED
uniform samplerBuffer uInstances;  // per instance kInstanceTexels texels: model-view, normal matrix, world
uniform int uInstanceOffset;       // this draw's first instance
int instanceBase() { return (uInstanceOffset + gl_InstanceID) * INSTANCE_TEXELS; }
mat4 instanceMatrix(int first) {
  int base = instanceBase() + first;
  return mat4(texelFetch(uInstances, base), texelFetch(uInstances, base + 1), texelFetch(uInstances, base + 2),
              texelFetch(uInstances, base + 3));
}
mat3 instanceNormalMatrix() {
  int base = instanceBase() + 4;
  return mat3(texelFetch(uInstances, base).xyz, texelFetch(uInstances, base + 1).xyz,
              texelFetch(uInstances, base + 2).xyz);
}
#define MODEL_VIEW instanceMatrix(0)
#define NORMAL_MATRIX instanceNormalMatrix()
#define WORLD instanceMatrix(7)
#else
#define MODEL_VIEW uModelView
#define NORMAL_MATRIX uNormalMatrix
#define WORLD uWorld
#endif
#ifdef SKINNED
uniform samplerBuffer uJoints;  // per joint 8 texels: the joint matrix, then its inverse transpose
uniform int uJointOffset;       // texel of this skin's first joint
#endif

out vec3 vViewPosition;
out vec3 vNormal;
out vec4 vTangent;  // xyz view space, w handedness
out vec2 vTexcoord0;
out vec2 vTexcoord1;
out vec4 vColor;
out vec3 vScenePosition;
out float vViewDepth;  // distance in front of the camera along -Z, scene units
#ifdef PICKING
out vec3 vModelPosition;  // the mesh's own space, after the morph targets, before the skin
out vec3 vModelNormal;
flat out int vInstance;  // the instance's texel (uInstanceOffset + gl_InstanceID), -1 not instanced
#endif
#if defined(TRANSMISSION) && defined(VOLUME)
flat out mat3 vMeshFromView;  // the inverse of the model-view's 3x3: the volume's thickness is in mesh units
#endif

#ifdef SKINNED
mat4 jointTexels(float joint, int which) {
  int base = uJointOffset + int(joint + 0.5) * 8 + which * 4;
  return mat4(texelFetch(uJoints, base), texelFetch(uJoints, base + 1), texelFetch(uJoints, base + 2),
              texelFetch(uJoints, base + 3));
}
#endif

void main() {
  vec3 position = aPosition;
  vec3 normal = aNormal;
  vec3 tangent = aTangent.xyz;
#ifdef MORPHED
  for (int t = 0; t < uMorphTargetCount; ++t) {
    float weight = texelFetch(uMorphWeights, uMorphWeightOffset + t).r;
    if (weight == 0.0) continue;
    int base = (gl_VertexID * uMorphTargetCount + t) * 3;
    position += weight * texelFetch(uMorphDeltas, base).xyz;
    normal += weight * texelFetch(uMorphDeltas, base + 1).xyz;
    tangent += weight * texelFetch(uMorphDeltas, base + 2).xyz;
  }
#endif
#ifdef SKINNED
  mat4 skin = mat4(0.0);
  mat4 skinNormal = mat4(0.0);
  for (int i = 0; i < 4; ++i) {
    skin += aWeights0[i] * jointTexels(aJoints0[i], 0) + aWeights1[i] * jointTexels(aJoints1[i], 0);
    skinNormal += aWeights0[i] * jointTexels(aJoints0[i], 1) + aWeights1[i] * jointTexels(aJoints1[i], 1);
  }
  vec4 scenePosition = skin * vec4(position, 1.0);
  vScenePosition = scenePosition.xyz;
  vec4 viewPosition = uModelView * scenePosition;
  vNormal = uNormalMatrix * (mat3(skinNormal) * normal);
  vTangent = vec4(mat3(uModelView) * (mat3(skin) * tangent), aTangent.w);
#else
  vScenePosition = (WORLD * vec4(position, 1.0)).xyz;
  vec4 viewPosition = MODEL_VIEW * vec4(position, 1.0);
  vNormal = NORMAL_MATRIX * normal;
  vTangent = vec4(mat3(MODEL_VIEW) * tangent, aTangent.w);
#endif
  vViewPosition = viewPosition.xyz;
  vTexcoord0 = aTexcoord0;
  vTexcoord1 = aTexcoord1;
  vColor = aColor0;
  vViewDepth = -viewPosition.z;
#ifdef PICKING
  vModelPosition = position;
  vModelNormal = normal;
#ifdef INSTANCED
  vInstance = uInstanceOffset + gl_InstanceID;
#else
  vInstance = -1;
#endif
#endif
#if defined(TRANSMISSION) && defined(VOLUME)
#ifdef SKINNED
  vMeshFromView = transpose(uNormalMatrix);
#else
  vMeshFromView = transpose(NORMAL_MATRIX);
#endif
#endif
  gl_Position = projection * viewPosition;
}
