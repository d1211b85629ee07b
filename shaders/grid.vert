// The ground grid's square (render/ground_grid.h), from gl_VertexID alone: a strip of 4 corners in the
// plane, out to uExtent along each axis; the plane coordinates go to the fragment shader.
uniform mat4 uModelViewProjection;  // scene space to clip space
uniform vec3 uCenter, uAxisU, uAxisV;
uniform float uExtent;
out vec2 vPlane;  // scene units from the grid's centre along uAxisU, uAxisV

void main() {
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vPlane = corner * uExtent;
  gl_Position = uModelViewProjection * vec4(uCenter + vPlane.x * uAxisU + vPlane.y * uAxisV, 1.0);
}
