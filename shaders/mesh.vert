#version 330 core
// One vertex of a glTF triangle: object space in, clip space out, normal in view space for lighting,
// and for the measuring modes the rest-pose scene position and the linear depth.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's upper 3x3
uniform mat4 uWorld;         // the node's rest-pose world matrix (scene space, before the orientation)

out vec3 vNormal;
out vec2 vTexcoord;
out vec3 vScenePosition;
out float vViewDepth;        // distance in front of the camera along -Z, scene units

void main() {
  vNormal = uNormalMatrix * aNormal;
  vTexcoord = aTexcoord;
  vScenePosition = (uWorld * vec4(aPosition, 1.0)).xyz;
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewDepth = -viewPosition.z;
  gl_Position = uProjection * viewPosition;
}
