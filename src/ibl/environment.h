#pragma once
// Image-based light, GL-free: an equirectangular radiance map, prefiltered for the split-sum
// approximation of the glTF BRDF (Appendix B): a GGX-prefiltered cube map (one mip level per roughness
// step), the diffuse irradiance as 9 spherical-harmonic coefficients, and the BRDF lookup table.
// The renderer uploads what this computes; nothing here touches GL. docs/IBL.md has the figures.
//
// SPACE. Environment space = view space: +X right, +Y up, +Z towards the viewer (the camera looks down
// -Z). The renderer keeps the environment fixed to the camera: it looks up view-space directions as they are.
//
// EQUIRECTANGULAR MAP (EnvironmentMap). W x H pixels, rows top first; pixel (i, j) covers
// u in [i/W, (i+1)/W), v in [j/H, (j+1)/H), its centre at ((i + 0.5)/W, (j + 0.5)/H). Direction of (u, v):
//   phi = 2 pi (u - 0.5),  theta = pi v,  d = (-sin(theta) sin(phi), cos(theta), sin(theta) cos(phi))
// and back:  u = 0.5 + atan2(-d.x, d.z) / (2 pi)  (in [0, 1)),  v = acos(d.y) / pi.
// So the top row is +Y, the bottom row -Y; the centre column (u = 0.5) is +Z (behind the camera: what a
// mirror sphere shows at its centre), u = 0.25 is +X, u = 0.75 is -X, u = 0 (= 1) is -Z (straight ahead).
// This is the Khronos Sample Viewer's mapping at its environment rotation of 90 degrees about +Y (the
// value the reference renderer setup uses, docs/IBL.md): its panorama_to_cubemap.frag maps g to
// (0.5 + atan2(g.z, g.x) / 2pi, acos(g.y) / pi) after its y-flipped face scan, and its shaders look up
// g = rotateY(90 deg) d = (d.z, d.y, -d.x); so one .hdr gives the same reflections in both.
// Reading a .hdr: its first scanline is the top row (v = 0), its first pixel u = 0.
//
// CUBE MAP (PrefilteredEnvironment::levels). OpenGL's convention (GL 4.6 spec, table 8.19). Faces in the
// order +X, -X, +Y, -Y, +Z, -Z (face f uploads to GL_TEXTURE_CUBE_MAP_POSITIVE_X + f). Texel (i, j) of a
// face n texels wide has s = (i + 0.5)/n, t = (j + 0.5)/n, where j is its row in memory, row 0 first, as
// glTexImage2D takes rows (t = 0 first); with sc = 2s - 1, tc = 2t - 1 its (unnormalised) direction is
//   +X: ( 1, -tc, -sc)   -X: (-1, -tc,  sc)   +Y: ( sc,  1,  tc)
//   -Y: (sc, -1, -tc)    +Z: (sc, -tc,  1)    -Z: (-sc, -tc, -1)
// Memory: levels[l][((f * n + j) * n + i) * 3 + c], n = size >> l, c = R, G, B (linear radiance).
//
// UPLOAD (renderer). For each level l and face f: glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l,
// GL_RGB16F, n, n, 0, GL_RGB, GL_FLOAT, levels[l].data() + f * n * n * 3). The chain stops above 1x1, so
// set GL_TEXTURE_MAX_LEVEL = levels.size() - 1 (else the texture is incomplete); GL_LINEAR_MIPMAP_LINEAR,
// GL_CLAMP_TO_EDGE, glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS). Values are clamped to kMaxRadiance, which
// GL_RGB16F holds. Specular: textureLod(cube, reflect(-v, n), roughness * (levels.size() - 1)) times
// (f0 * A + f90 * B) from the LUT. The blurred background (--background environment): textureLod at the
// level for roughness ~0.5, i.e. lod 0.5 * (levels.size() - 1).
//
// IRRADIANCE. irradiance[k] are the coefficients c_k of E(n) / pi in the real spherical harmonics
//   Y0 = 0.282095, Y1 = 0.488603 y, Y2 = 0.488603 z, Y3 = 0.488603 x, Y4 = 1.092548 x y,
//   Y5 = 1.092548 y z, Y6 = 0.315392 (3 z^2 - 1), Y7 = 1.092548 x z, Y8 = 0.546274 (x^2 - y^2)
// (n = (x, y, z), environment space): diffuse radiance = albedo * max(0, sum_k c_k Y_k(n)). They are the
// radiance's projections L_k times A_l / pi (Ramamoorthi and Hanrahan 2001: A_0 = pi, A_1 = 2pi/3,
// A_2 = pi/4), so 1, 2/3, 2/3, 2/3, 1/4 x 5. A constant radiance c gives E / pi = c everywhere.
//
// BRDF LUT. brdfLookupTable(size, samples): size x size texels, RG float, texel (i, j) at
// memory [(j * size + i) * 2]: NdotV = (i + 0.5)/size, roughness = (j + 0.5)/size (row 0 at roughness ~0).
// R = A, G = B with  integral of f_spec(v, l) (n.l) dl = f0 A + f90 B  for the glTF specular BRDF:
// D = GGX, V = height-correlated Smith (Appendix B), alpha = roughness^2, F = Schlick. Upload as
// GL_RG16F (or GL_RG32F), GL_RG, GL_FLOAT, rows as given, GL_LINEAR, GL_CLAMP_TO_EDGE; sample at
// texture(lut, vec2(NdotV, roughness)).
//
// SHEEN TABLE (KHR_materials_sheen). sheenAlbedoTable(size, samples): size x size floats in the BRDF
// LUT's layout (texel (i, j) at memory [j * size + i]: NdotV = (i + 0.5)/size, sheen roughness
// (j + 0.5)/size): E = integral of D V (n.l) dl, the directional albedo of the extension's sheen BRDF of
// colour 1 ("Charlie" D and V, alpha = sheenRoughness^2). It scales the base layer (1 - max(sheenColor) E)
// and the sheen's image light (sheenColor E times the sheen cube). The renderer puts it in the LUT's A.
//
// SHEEN CUBE. prefilterSheen(environment, samples): the environment's mirror level filtered with the
// Charlie distribution, as many levels as the GGX cube, level l for sheen roughness l / (levels - 1),
// faces half the GGX cube's (max(1, (size / 2) >> l)): the lobes are broad. Sampled at
// textureLod(sheenCube, reflect(-v, n), sheenRoughness * (levels - 1)).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ibl/environment_source.h"

namespace quatview {

// Linear RGB radiance in the equirectangular layout above.
struct EnvironmentMap {
  int width = 0, height = 0;
  std::vector<float> rgb;  // width * height * 3, rows top first
};

struct PrefilteredEnvironment {
  int size = 0;  // edge of the level-0 cube face, pixels
  // levels[l]: 6 faces x size_l^2 x RGB float, size_l = max(1, size >> l); level l is prefiltered for
  // roughness l / (levels.size() - 1) (level 0 is the mirror image).
  std::vector<std::vector<float>> levels;
  std::array<glm::vec3, 9> irradiance{};  // SH coefficients of E(n) / pi (so diffuse = albedo * value)
};

// Radiance above this (the largest half float) is clamped when a map is read or prefiltered.
inline constexpr float kMaxRadiance = 65504.0f;

// ---- Mappings (the formulas above) ----
glm::vec3 equirectDirection(glm::vec2 uv);                 // unit direction of (u, v)
glm::vec2 equirectCoordinates(const glm::vec3& d);         // (u, v) of a direction (any length > 0)
glm::vec3 cubeTexelDirection(int face, float s, float t);  // unit direction of (s, t) on a face
struct CubeCoordinates {
  int face = 0;
  float s = 0.5f, t = 0.5f;
};
CubeCoordinates cubeCoordinates(const glm::vec3& d);  // the face of the largest |component|, and (s, t)

// Bilinear radiance of `map` at (u, v): u wraps, v clamps to the top and bottom rows.
glm::vec3 sampleEquirect(const EnvironmentMap& map, glm::vec2 uv);

// ---- Prefiltering ----
struct PrefilterSettings {
  int size = 128;                    // level-0 face edge, a power of two
  int levels = 6;                    // size >> (levels - 1) >= 1
  int samples = 256;                 // GGX samples per texel of levels >= 1
  int version() const { return 1; }  // of the algorithm: part of the cache key
};

// Level 0: the map resampled onto the cube (area-averaged). Level l >= 1: for n = v = r = the texel's
// direction, the NdotL-weighted average of radiance over GGX-sampled l = reflect(-v, h) (Hammersley
// points, alpha = roughness^2), each sample read from the level-0 cube's box-filtered mip chain at the
// level whose texel matches the sample's solid angle (Colbert and Krivanek, GPU Gems 3, ch. 20).
// Threads: up to std::thread::hardware_concurrency(); the result does not depend on their number.
PrefilteredEnvironment prefilterEnvironment(const EnvironmentMap& map, const PrefilterSettings& settings = {});

// The SH coefficients of E / pi above, from every pixel of `map` weighted by its exact solid angle.
std::array<glm::vec3, 9> irradianceCoefficients(const EnvironmentMap& map);
// sum_k c_k Y_k(n) (not clamped): E(n) / pi for a unit n.
glm::vec3 evaluateIrradiance(const std::array<glm::vec3, 9>& coefficients, const glm::vec3& n);

// The split-sum BRDF table: for (n.v, roughness) in [0,1]^2 on a size x size grid (texel centres), the
// scale A and bias B of f0 (A * f0 + B), RG float, row 0 at roughness 0; `samples` GGX samples a texel.
std::vector<float> brdfLookupTable(int size, int samples);

// The table the renderer uploads: brdfLookupTable(kBrdfLutSize, kBrdfLutSamples), baked at build time.
inline constexpr int kBrdfLutSize = 64;
inline constexpr int kBrdfLutSamples = 4096;
const std::vector<float>& bakedBrdfLookupTable();

// The hemispherical mean of Schlick's (1 - v.h)^5 under a cosine-weighted light direction,
// G(n.v) = integral of (1 - v.h)^5 (n.l) / pi over the hemisphere, at n.v = (i + 0.5) / size: the mean of
// Schlick's F over the diffuse lobe is f0 + (1 - f0) G, the weight 1 - F of Appendix B's diffuse term
// integrated (the renderer's image light without energy compensation). samples^2 stratified directions.
std::vector<float> diffuseFresnelTable(int size, int samples);
// The table the renderer uploads: diffuseFresnelTable(kBrdfLutSize, kDiffuseFresnelSamples), baked at build time.
inline constexpr int kDiffuseFresnelSamples = 64;
const std::vector<float>& bakedDiffuseFresnelTable();

// The sheen's directional albedo E (the table above), Charlie half vectors importance-sampled.
std::vector<float> sheenAlbedoTable(int size, int samples);
// The table the renderer uploads: sheenAlbedoTable(kBrdfLutSize, kSheenAlbedoSamples), baked at build time.
inline constexpr int kSheenAlbedoSamples = 4096;
const std::vector<float>& bakedSheenAlbedoTable();

// The sheen cube above, in the layout of PrefilteredEnvironment::levels.
struct SheenEnvironment {
  int size = 0;  // edge of the level-0 face
  std::vector<std::vector<float>> levels;
};
// Level l: for n = v = r the texel's direction, the n.l-weighted mean of radiance over l = reflect(-v, h)
// with h drawn from the Charlie distribution restricted to the h that keep l above the horizon (so no
// sample is lost), each read from the mirror level's box-filtered chain at the level of its solid angle,
// as the GGX levels are. Computed only for materials with a sheen (a few hundred ms for 128-px faces).
inline constexpr int kSheenSamples = 256;
SheenEnvironment prefilterSheen(const PrefilteredEnvironment& environment, int samples = kSheenSamples);
// The sheen cube the renderer uploads: for the bundled studio (studioEnvironment()) the one baked at build
// time (prefilterSheen with the studio's sample count), for any other environment prefilterSheen's.
SheenEnvironment sheenEnvironment(const PrefilteredEnvironment& environment);

// ---- Loading ----
// Budget of a user .hdr: width * height at most this (refused from the header, before decoding):
// 4096 x 4096 (a 4K panorama of 4096 x 2048, or 5760 x 2880). Decoding holds the file, stb_image's
// buffer and the map at once (28 bytes a pixel: 4 + 12 + 12): an 8K panorama (8192 x 4096) would
// peak near 0.95 GB, over the 1 GiB budget of hostile input with a GL context beside it.
inline constexpr std::uint64_t kMaxEnvironmentPixels = std::uint64_t{4096} * 4096;

struct EnvironmentLoadOptions {
  std::uint64_t maxPixels = kMaxEnvironmentPixels;
  PrefilterSettings settings;  // for user .hdr files (the studio is baked with its own)
  // Where prefiltered .hdr files are kept: "" = $XDG_CACHE_HOME/quatview, else ~/.cache/quatview;
  // no cache when neither variable is set, or when the folder cannot be made.
  std::string cacheDir;
  bool useCache = true;
};

// The studio (baked into the binary: no work), no image light (nullptr), or the .hdr prefiltered or
// read from the cache (a file named by a hash of the .hdr's bytes and the settings; a corrupt cache
// file is ignored and rewritten). Bad files: InputError naming the file and the reason.
std::shared_ptr<const PrefilteredEnvironment> loadEnvironment(const EnvironmentSource& source,
                                                              const EnvironmentLoadOptions& options = {});

// The bundled studio (decoded once, shared): soft rectangular lights over a dim grey room.
std::shared_ptr<const PrefilteredEnvironment> studioEnvironment();

}  // namespace quatview
