// Analytic grid lines about one pixel wide (the distance to the nearest line in pixels, from the plane
// coordinates' screen derivatives), fading out towards the edge, and where lines come closer than a few
// pixels (far away or at grazing angles), so they never alias into moire.
in vec2 vPlane;
uniform float uSpacing;  // scene units between lines
uniform float uExtent;
uniform vec4 uColor;  // sRGB, and the opacity of a line close by
layout(location = 0) out vec4 fragColor;

void main() {
  vec2 cells = vPlane / uSpacing;
  vec2 perPixel = fwidth(cells);
  vec2 pixelsToLine = abs(fract(cells - 0.5) - 0.5) / max(perPixel, vec2(1e-6));
  float line = 1.0 - min(min(pixelsToLine.x, pixelsToLine.y), 1.0);
  float dense = 1.0 - smoothstep(0.15, 0.4, max(perPixel.x, perPixel.y));
  float edge = 1.0 - smoothstep(0.4, 1.0, length(vPlane) / uExtent);
  float alpha = uColor.a * line * dense * edge;
  if (alpha <= 0.0) discard;
  fragColor = vec4(uColor.rgb, alpha);
}
