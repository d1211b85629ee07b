#version 330 core
// One vertex of a glTF triangle: object space in, clip space out, normal in view space for lighting.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aTexcoord;

uniform mat4 uModelView;
uniform mat4 uProjection;
uniform mat3 uNormalMatrix;  // inverse transpose of uModelView's upper 3x3

out vec3 vNormal;
out vec2 vTexcoord;

void main() {
  vNormal = uNormalMatrix * aNormal;
  vTexcoord = aTexcoord;
  gl_Position = uProjection * (uModelView * vec4(aPosition, 1.0));
}
