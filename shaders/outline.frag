// The selection's outline: the pixels outside the selection's mask within uRadius pixels of it (a
// square dilation minus the mask), in uColor; everything else is left as the frame drew it.
uniform sampler2D uMask;  // R8: 1 where the selected primitives cover the pixel
uniform vec4 uColor;
uniform int uRadius;
out vec4 fragColor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(uMask, 0) - 1;
  if (texelFetch(uMask, p, 0).r > 0.5) discard;
  for (int dy = -uRadius; dy <= uRadius; ++dy)
    for (int dx = -uRadius; dx <= uRadius; ++dx)
      if (texelFetch(uMask, clamp(p + ivec2(dx, dy), ivec2(0), last), 0).r > 0.5) {
        fragColor = uColor;
        return;
      }
  discard;
}
