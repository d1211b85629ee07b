// The image-based light (ibl/environment.h): mappings, prefiltering, SH irradiance, the BRDF table,
// the .hdr reader and the cache. Every reference here is computed by code of its own (brute-force sums
// over the sphere or the hemisphere, written from the formulas in the header and glTF Appendix B), and
// each comparison is shown to fail on a deliberately wrong input.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "ibl/environment.h"
#include "ibl/environment_cache.h"
#include "ibl/environment_hdr.h"
#include "ibl/environment_packing.h"
#include "ibl/environment_studio.h"
#include "ibl/ibl_sampling.h"
#include "image/png.h"

namespace quatview {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The coordinate of texel i's centre on an n-texel axis.
float centre(int i, int n) { return (static_cast<float>(i) + 0.5f) / static_cast<float>(n); }

std::string outputPath(const std::string& name) { return std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/" + name; }

// An equirectangular map from a radiance function of the direction (pixel centres, the header's formula
// written out again here).
EnvironmentMap makeMap(int width, const std::function<glm::vec3(const glm::dvec3&)>& radiance) {
  EnvironmentMap map{width, width / 2, {}};
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const double phi = 2 * kPi * ((i + 0.5) / map.width - 0.5), theta = kPi * (j + 0.5) / map.height;
      const glm::vec3 c =
          radiance({-std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi)});
      map.rgb.insert(map.rgb.end(), {c.r, c.g, c.b});
    }
  }
  return map;
}

// make_hdr.py's "sky" (in environment space): 0.9-1.0 above, 0.15 below, blended over y in [-0.1, 0.1].
glm::vec3 sky(const glm::dvec3& d) {
  const float t = static_cast<float>(std::clamp((d.y + 0.1) / 0.2, 0.0, 1.0));
  return glm::mix(glm::vec3(0.15f), glm::vec3(0.9f, 0.95f, 1.0f), t);
}

// A sky with a warm blob towards +X+Z: directional detail for the prefilter and the SH.
glm::vec3 skyWithSun(const glm::dvec3& d) {
  const double c = glm::dot(d, glm::normalize(glm::dvec3(1, 0.3, 1)));
  return sky(d) + glm::vec3(3.0f, 2.0f, 1.0f) * static_cast<float>(std::exp(8.0 * (c - 1.0)));
}

// Sum over the map's pixels of f(direction) * radiance * solid angle (exact row-band solid angles).
glm::dvec3 sphereSum(const EnvironmentMap& map, const std::function<double(const glm::dvec3&)>& f) {
  glm::dvec3 sum(0.0);
  for (int j = 0; j < map.height; ++j) {
    const double theta = kPi * (j + 0.5) / map.height;
    const double band = 2 * kPi / map.width * (std::cos(kPi * j / map.height) - std::cos(kPi * (j + 1) / map.height));
    for (int i = 0; i < map.width; ++i) {
      const double phi = 2 * kPi * ((i + 0.5) / map.width - 0.5);
      const glm::dvec3 d(-std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      const double w = f(d);
      if (w == 0.0) continue;
      const float* p = &map.rgb[(static_cast<std::size_t>(j) * map.width + i) * 3];
      sum += glm::dvec3(p[0], p[1], p[2]) * (w * band);
    }
  }
  return sum;
}

std::vector<glm::dvec3> randomDirections(int count, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<double> normal;
  std::vector<glm::dvec3> out;
  while (static_cast<int>(out.size()) < count) {
    const glm::dvec3 d(normal(random), normal(random), normal(random));
    if (glm::length(d) > 1e-3) out.push_back(glm::normalize(d));
  }
  return out;
}

glm::vec3 texel(const PrefilteredEnvironment& e, int level, int face, int i, int j) {
  const int n = std::max(1, e.size >> level);
  const float* p = &e.levels[level][((static_cast<std::size_t>(face) * n + j) * n + i) * 3];
  return {p[0], p[1], p[2]};
}

double relativeError(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::length(a - b) / std::max(1e-9, glm::length(b));
}

// ---- Mappings ----

TEST(EnvironmentMapping, EquirectKnownPoints) {
  const auto near = [](glm::vec2 a, glm::vec2 b) { return glm::length(a - b) < 1e-6f; };
  EXPECT_NEAR(equirectCoordinates({0, 1, 0}).y, 0.0f, 1e-6f);  // +Y is the top row
  EXPECT_NEAR(equirectCoordinates({0, -1, 0}).y, 1.0f, 1e-6f);
  EXPECT_TRUE(near(equirectCoordinates({0, 0, 1}), {0.5f, 0.5f}));  // +Z (behind the camera): the centre
  EXPECT_TRUE(near(equirectCoordinates({1, 0, 0}), {0.25f, 0.5f}));
  EXPECT_TRUE(near(equirectCoordinates({-1, 0, 0}), {0.75f, 0.5f}));
  EXPECT_TRUE(near(equirectCoordinates({0, 0, -1}), {0.0f, 0.5f}));  // -Z (ahead): the seam, u = 0
  EXPECT_TRUE(near(equirectCoordinates({1, 1, 0}), {0.25f, 0.25f}));
  EXPECT_LT(glm::length(equirectDirection({0.5f, 0.5f}) - glm::vec3(0, 0, 1)), 1e-6f);
  EXPECT_LT(glm::length(equirectDirection({0.25f, 0.5f}) - glm::vec3(1, 0, 0)), 1e-6f);
  EXPECT_LT(glm::length(equirectDirection({0.3f, 0.0f}) - glm::vec3(0, 1, 0)), 1e-6f);
}

TEST(EnvironmentMapping, EquirectRoundTrips) {
  for (const glm::dvec3& d : randomDirections(2000, 1)) {
    const glm::vec2 uv = equirectCoordinates(glm::vec3(d));
    ASSERT_GE(uv.x, 0.0f);
    ASSERT_LT(uv.x, 1.0f);
    EXPECT_LT(glm::length(glm::dvec3(equirectDirection(uv)) - d), 1e-5) << d.x << " " << d.y << " " << d.z;
  }
}

TEST(EnvironmentMapping, CubeFacesFollowTheGlTable) {
  // Face centres and the corners of the GL specification's table 8.19, written out.
  const glm::vec3 centres[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  // Direction of (s, t) = (1, 1): sc = tc = 1.
  const glm::vec3 corners[6] = {{1, -1, -1}, {-1, -1, 1}, {1, 1, 1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, -1}};
  for (int f = 0; f < 6; ++f) {
    EXPECT_LT(glm::length(cubeTexelDirection(f, 0.5f, 0.5f) - centres[f]), 1e-6f) << f;
    EXPECT_LT(glm::length(cubeTexelDirection(f, 1.0f, 1.0f) - glm::normalize(corners[f])), 1e-6f) << f;
  }
  // Row 0 of +Y (t near 0) looks towards -Z, ahead of the camera; row 0 of the side faces looks up.
  EXPECT_LT(cubeTexelDirection(2, 0.5f, 0.01f).z, -0.69f);
  EXPECT_GT(cubeTexelDirection(4, 0.5f, 0.01f).y, 0.69f);
}

TEST(EnvironmentMapping, CubeTexelsRoundTrip) {
  const int n = 16;
  for (int f = 0; f < 6; ++f) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const float s = centre(i, n), t = centre(j, n);
        const CubeCoordinates c = cubeCoordinates(cubeTexelDirection(f, s, t) * 3.0f);
        ASSERT_EQ(c.face, f);
        EXPECT_NEAR(c.s, s, 1e-6f);
        EXPECT_NEAR(c.t, t, 1e-6f);
      }
    }
  }
}

// ---- Prefiltering ----

TEST(EnvironmentPrefilter, ConstantStaysConstantAtEveryLevel) {
  const glm::vec3 c(0.5f, 1.0f, 2.0f);
  const auto largestError = [](const PrefilteredEnvironment& e, const glm::vec3& expected) {
    double worst = 0.0;
    for (const std::vector<float>& level : e.levels) {
      for (std::size_t k = 0; k < level.size(); ++k) {
        const float want = expected[static_cast<int>(k % 3)];
        worst = std::max(worst, static_cast<double>(std::abs(level[k] - want) / want));
      }
    }
    for (const glm::dvec3& n : randomDirections(200, 2)) {
      worst = std::max(worst, relativeError(evaluateIrradiance(e.irradiance, glm::vec3(n)), expected));
    }
    return worst;
  };
  const PrefilterSettings settings{16, 5, 64};
  const PrefilteredEnvironment constant = prefilterEnvironment(makeMap(256, [&](auto&) { return c; }), settings);
  ASSERT_EQ(constant.levels.size(), 5u);
  for (int l = 0; l < 5; ++l) EXPECT_EQ(constant.levels[l].size(), 6u * (16 >> l) * (16 >> l) * 3);
  EXPECT_LT(largestError(constant, c), 1e-4);
  // The check fails on a map that is constant except for one brighter pixel.
  EnvironmentMap spot = makeMap(256, [&](auto&) { return c; });
  spot.rgb[std::size_t{64 * 256 + 40} * 3] *= 4.0f;
  const double spotError = largestError(prefilterEnvironment(spot, settings), c);
  std::printf("constant map: largest relative error %.2e (one pixel 4x: %.2e)\n", largestError(constant, c), spotError);
  EXPECT_GT(spotError, 1e-3);
}

// E(n) / pi by brute force: sum of L max(0, n.w) dw / pi over the map's pixels.
glm::dvec3 bruteIrradiance(const EnvironmentMap& map, const glm::dvec3& n) {
  return sphereSum(map, [&](const glm::dvec3& d) { return std::max(0.0, glm::dot(n, d)); }) / kPi;
}

TEST(EnvironmentPrefilter, ShIrradianceMatchesTheCosineIntegral) {
  const EnvironmentMap map = makeMap(256, skyWithSun);
  const std::array<glm::vec3, 9> sh = irradianceCoefficients(map);
  const auto largestError = [&](const std::array<glm::vec3, 9>& coefficients) {
    double worst = 0.0;
    for (const glm::dvec3& n : randomDirections(40, 3)) {
      worst = std::max(worst, relativeError(evaluateIrradiance(coefficients, glm::vec3(n)), bruteIrradiance(map, n)));
    }
    return worst;
  };
  // Order-2 SH keeps irradiance within a few percent (Ramamoorthi and Hanrahan: under 3% on average for
  // real environments); this map's sun blob is the hard case.
  const double error = largestError(sh);
  EXPECT_LT(error, 0.03);
  std::printf("SH irradiance vs cosine integral: largest relative error %.4f\n", error);
  // Without the clamped-cosine convolution of band 1 (A_1 / pi = 2/3 left out) the check fails.
  std::array<glm::vec3, 9> unconvolved = sh;
  for (int k = 1; k <= 3; ++k) unconvolved[k] *= 1.5f;
  const double unconvolvedError = largestError(unconvolved);
  std::printf("SH without band 1's 2/3: %.4f\n", unconvolvedError);
  EXPECT_GT(unconvolvedError, 0.05);
}

// The GGX-prefiltered radiance at n = v = r by brute force over the sphere: the n.l-weighted mean of L
// with the density of l, D(h) / 4 (h = the half vector of n and l), as the estimator's expectation.
glm::dvec3 bruteGgx(const EnvironmentMap& map, const glm::dvec3& n, double alpha) {
  const double a2 = alpha * alpha;
  const auto weight = [&](const glm::dvec3& l) {
    const double nDotL = glm::dot(n, l);
    if (nDotL <= 0.0) return 0.0;
    const double nDotH = glm::dot(n, glm::normalize(n + l));
    const double q = nDotH * nDotH * (a2 - 1.0) + 1.0;
    return nDotL * a2 / (kPi * q * q);
  };
  EnvironmentMap white = map;
  std::fill(white.rgb.begin(), white.rgb.end(), 1.0f);
  return sphereSum(map, weight) / sphereSum(white, weight).x;
}

TEST(EnvironmentPrefilter, GgxLevelsMatchABruteForceIntegral) {
  const EnvironmentMap map = makeMap(512, skyWithSun);
  const PrefilterSettings settings{64, 6, 256};
  const PrefilteredEnvironment e = prefilterEnvironment(map, settings);
  // Texels of +X (the sun's side), +Y, +Z and -Y at every rough level.
  double worst = 0.0, worstWrong = 0.0;
  for (int l = 2; l < 6; ++l) {
    const int n = 64 >> l;
    const double roughness = l / 5.0;
    for (int f : {0, 2, 4, 3}) {
      for (const glm::ivec2 ij : {glm::ivec2(n / 2, n / 2), glm::ivec2(0, n - 1)}) {
        const glm::dvec3 dir = cubeTexelDirection(f, centre(ij.x, n), centre(ij.y, n));
        const glm::dvec3 expected = bruteGgx(map, dir, roughness * roughness);
        const glm::dvec3 actual = texel(e, l, f, ij.x, ij.y);
        worst = std::max(worst, relativeError(actual, expected));
        // A prefilter that took alpha = roughness (not roughness^2) would be this far off.
        worstWrong = std::max(worstWrong, relativeError(actual, bruteGgx(map, dir, roughness)));
      }
    }
  }
  std::printf("GGX levels 2-5 vs brute force: largest relative error %.4f (alpha = roughness: %.4f)\n", worst,
              worstWrong);
  EXPECT_LT(worst, 0.04);
  EXPECT_GT(worstWrong, 0.1);
}

// A smooth map (no kinks, so a texel's area average is its centre's value to first order).
glm::vec3 smoothSky(const glm::dvec3& d) {
  return glm::vec3(0.5f, 0.6f, 0.7f) + 0.4f * static_cast<float>(d.y) + 0.2f * static_cast<float>(d.x * d.z) +
         glm::vec3(3.0f, 2.0f, 1.0f) *
             static_cast<float>(std::exp(8.0 * (glm::dot(d, glm::normalize(glm::dvec3(1, 0.3, 1))) - 1.0)));
}

TEST(EnvironmentPrefilter, MirrorLevelIsTheMap) {
  const EnvironmentMap map = makeMap(512, smoothSky);
  const PrefilteredEnvironment e = prefilterEnvironment(map, {64, 6, 64});
  double worst = 0.0;
  for (int f = 0; f < 6; ++f) {
    for (int j = 0; j < 64; j += 7) {
      for (int i = 0; i < 64; i += 5) {
        const glm::dvec3 d = cubeTexelDirection(f, centre(i, 64), centre(j, 64));
        const double err = relativeError(texel(e, 0, f, i, j), smoothSky(d));
        worst = std::max(worst, err);
      }
    }
  }
  EXPECT_LT(worst, 0.005);  // the texel's area average
  // The same check on a cube read with a mirrored face order (+X and -X swapped) fails.
  PrefilteredEnvironment swapped = e;
  const std::ptrdiff_t face = std::ptrdiff_t{64} * 64 * 3;
  std::swap_ranges(swapped.levels[0].begin(), swapped.levels[0].begin() + face, swapped.levels[0].begin() + face);
  const double swappedError =
      relativeError(texel(swapped, 0, 0, 32, 32), smoothSky(cubeTexelDirection(0, centre(32, 64), centre(32, 64))));
  std::printf("mirror level vs map: largest relative error %.4f (+X and -X swapped: %.4f)\n", worst, swappedError);
  EXPECT_GT(swappedError, 0.2);
}

// ---- The BRDF table ----

// A and B by a midpoint sum over l in spherical coordinates (no importance sampling, nothing shared with
// the table's code), for glTF Appendix B's D and V or a caller's visibility.
using Visibility = std::function<double(double nDotL, double nDotV, double a2)>;

double heightCorrelated(double nDotL, double nDotV, double a2) {
  return 0.5 / (nDotL * std::sqrt(nDotV * nDotV * (1 - a2) + a2) + nDotV * std::sqrt(nDotL * nDotL * (1 - a2) + a2));
}

// The separable Smith-GGX visibility, G1(l) G1(v) / (4 n.l n.v): not the glTF one.
double separable(double nDotL, double nDotV, double a2) {
  const auto g1 = [a2](double c) { return 2 * c / (c + std::sqrt(a2 + (1 - a2) * c * c)); };
  return g1(nDotL) * g1(nDotV) / (4 * nDotL * nDotV);
}

glm::dvec2 bruteLut(double nDotV, double roughness, const Visibility& visibility) {
  const double a2 = std::pow(roughness, 4);
  const glm::dvec3 v(std::sqrt(1 - nDotV * nDotV), 0, nDotV);
  const int steps = 768;
  glm::dvec2 sum(0.0);
  for (int j = 0; j < steps; ++j) {
    const double theta = 0.5 * kPi * (j + 0.5) / steps;
    for (int i = 0; i < 2 * steps; ++i) {
      const double phi = kPi * (i + 0.5) / steps;
      const glm::dvec3 l(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const glm::dvec3 h = glm::normalize(l + v);
      const double q = h.z * h.z * (a2 - 1) + 1;
      const double d = a2 / (kPi * q * q);
      const double f = d * visibility(l.z, nDotV, a2) * l.z * std::sin(theta) * (0.5 * kPi / steps) * (kPi / steps);
      const double fresnel = std::pow(1 - glm::dot(v, h), 5);
      sum += glm::dvec2((1 - fresnel) * f, fresnel * f);
    }
  }
  return sum;
}

TEST(EnvironmentBrdfLut, MatchesABruteForceIntegral) {
  const std::vector<float>& lut = bakedBrdfLookupTable();
  ASSERT_EQ(lut.size(), static_cast<std::size_t>(kBrdfLutSize * kBrdfLutSize * 2));
  const auto at = [&](int i, int j) {
    const std::size_t k = (static_cast<std::size_t>(j) * kBrdfLutSize + i) * 2;
    return glm::dvec2(lut[k], lut[k + 1]);
  };
  double worst = 0.0, worstWrong = 0.0;
  for (const glm::ivec2 ij : {glm::ivec2(32, 32), glm::ivec2(57, 19), glm::ivec2(12, 51), glm::ivec2(45, 8),
                              glm::ivec2(3, 40), glm::ivec2(63, 63)}) {
    const double nDotV = (ij.x + 0.5) / kBrdfLutSize, roughness = (ij.y + 0.5) / kBrdfLutSize;
    const glm::dvec2 expected = bruteLut(nDotV, roughness, heightCorrelated);
    worst = std::max(worst, glm::length(at(ij.x, ij.y) - expected));
    worstWrong = std::max(worstWrong, glm::length(at(ij.x, ij.y) - bruteLut(nDotV, roughness, separable)));
    std::printf("LUT n.v %.3f roughness %.3f: table (%.4f, %.4f) brute force (%.4f, %.4f)\n", nDotV, roughness,
                at(ij.x, ij.y).x, at(ij.x, ij.y).y, expected.x, expected.y);
  }
  EXPECT_LT(worst, 0.004);
  std::printf("LUT vs brute force: largest difference %.4f (separable Smith V: %.4f)\n", worst, worstWrong);
  EXPECT_GT(worstWrong, 0.02);  // a table with the separable Smith term is caught
}

TEST(EnvironmentBrdfLut, SmoothMirrorReflectsEverything) {
  // At roughness ~0 (row 0: 1/128) the lobe is a mirror: A + B = 1 (G = 1) wherever n.v is not grazing.
  const std::vector<float>& lut = bakedBrdfLookupTable();
  for (int i = 8; i < kBrdfLutSize; ++i)
    EXPECT_NEAR(lut[2 * std::size_t(i)] + lut[2 * std::size_t(i) + 1], 1.0f, 0.01f) << i;
  // B at normal incidence is the Schlick term's share: tiny; at grazing it grows.
  EXPECT_LT(lut[(kBrdfLutSize - 1) * 2 + 1], 0.01f);
  EXPECT_GT(lut[1], lut[(kBrdfLutSize - 1) * 2 + 1]);
}

TEST(EnvironmentBrdfLut, BakedIsTheFunction) {
  EXPECT_EQ(bakedBrdfLookupTable(), brdfLookupTable(kBrdfLutSize, kBrdfLutSamples));
  EXPECT_EQ(bakedDiffuseFresnelTable(), diffuseFresnelTable(kBrdfLutSize, kDiffuseFresnelSamples));
  EXPECT_EQ(bakedSheenAlbedoTable(), sheenAlbedoTable(kBrdfLutSize, kSheenAlbedoSamples));
}

// ---- The sheen (KHR_materials_sheen) ----

// The extension's "Charlie" distribution and visibility, written again from its text in double.
double charlieD(double nDotH, double alpha) {
  const double sin2 = std::max(0.0, 1 - nDotH * nDotH);
  return nDotH <= 0 || sin2 <= 0 ? 0.0 : (2 + 1 / alpha) * std::pow(sin2, 0.5 / alpha) / (2 * kPi);
}

double sheenLambda(double cosTheta, double alpha) {
  const auto l = [alpha](double x) {
    const double t = (1 - alpha) * (1 - alpha);
    return (21.5473 + (25.3245 - 21.5473) * t) /
               (1 + (3.82987 + (3.32435 - 3.82987) * t) * std::pow(x, 0.19823 + (0.16801 - 0.19823) * t)) +
           (-1.97760 + (-1.27393 + 1.97760) * t) * x + (-4.32054 + (-4.85967 + 4.32054) * t);
  };
  return cosTheta < 0.5 ? std::exp(l(cosTheta)) : std::exp(2 * l(0.5) - l(1 - cosTheta));
}

double ggxD(double nDotH, double alpha) {
  const double a2 = alpha * alpha, q = nDotH * nDotH * (a2 - 1) + 1;
  return a2 / (kPi * q * q);
}

using Distribution = std::function<double(double nDotH, double alpha)>;

// E(n.v) = integral of D V (n.l) dl by the midpoint rule in (cos theta, phi), nothing shared with the table.
double bruteSheenAlbedo(double nDotV, double roughness, const Distribution& distribution) {
  const double alpha = roughness * roughness;
  const glm::dvec3 v(std::sqrt(1 - nDotV * nDotV), 0, nDotV);
  const int steps = 512;
  double sum = 0.0;
  for (int j = 0; j < steps; ++j) {
    const double mu = (j + 0.5) / steps, s = std::sqrt(1 - mu * mu);
    for (int i = 0; i < steps; ++i) {
      const double phi = kPi * (i + 0.5) / steps;  // half the circle: the integrand is even in phi
      const glm::dvec3 l(s * std::cos(phi), s * std::sin(phi), mu);
      const double visibility = 1 / ((1 + sheenLambda(nDotV, alpha) + sheenLambda(mu, alpha)) * 4 * nDotV * mu);
      sum += distribution(glm::normalize(l + v).z, alpha) * visibility * mu;
    }
  }
  return 2 * sum * (1.0 / steps) * (kPi / steps);
}

TEST(EnvironmentSheen, DistributionIntegratesToOne) {
  // Projected-area normalisation: integral of D(h) (n.h) dh = 1, by the midpoint rule in theta_h, for
  // the distribution the table and the prefilter sample.
  for (const double roughness : {0.1, 0.3, 0.6, 1.0}) {
    const auto alpha = static_cast<float>(roughness * roughness);
    const int steps = 100000;
    double sum = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double theta = 0.5 * kPi * (k + 0.5) / steps;
      const auto sin2 = static_cast<float>(std::sin(theta) * std::sin(theta));
      sum += ibl::charlieDistribution(sin2, alpha) * std::cos(theta) * std::sin(theta);
    }
    sum *= 0.5 * kPi / steps * 2 * kPi;
    EXPECT_NEAR(sum, 1.0, 1e-3) << roughness;
    std::printf("Charlie D at roughness %.1f: integral of D (n.h) = %.5f\n", roughness, sum);
  }
}

TEST(EnvironmentSheen, AlbedoMatchesABruteForceIntegral) {
  const std::vector<float>& table = bakedSheenAlbedoTable();
  ASSERT_EQ(table.size(), static_cast<std::size_t>(kBrdfLutSize * kBrdfLutSize));
  double worst = 0.0, worstWrong = 0.0;
  for (const glm::ivec2 ij : {glm::ivec2(32, 32), glm::ivec2(57, 19), glm::ivec2(12, 51), glm::ivec2(45, 8),
                              glm::ivec2(3, 40), glm::ivec2(63, 63), glm::ivec2(0, 20), glm::ivec2(20, 60)}) {
    const double nDotV = (ij.x + 0.5) / kBrdfLutSize, roughness = (ij.y + 0.5) / kBrdfLutSize;
    const double actual = table[static_cast<std::size_t>(ij.y) * kBrdfLutSize + ij.x];
    const double expected = bruteSheenAlbedo(nDotV, roughness, charlieD);
    worst = std::max(worst, std::abs(actual - expected));
    // A table of GGX half vectors (Charlie replaced) would be this far off.
    worstWrong = std::max(worstWrong, std::abs(actual - bruteSheenAlbedo(nDotV, roughness, ggxD)));
    std::printf("sheen E n.v %.3f roughness %.3f: table %.4f brute force %.4f\n", nDotV, roughness, actual, expected);
  }
  std::printf("sheen E vs brute force: largest difference %.4f (GGX for Charlie: %.4f)\n", worst, worstWrong);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(worstWrong, 0.05);
}

// The Charlie-prefiltered radiance at n = v = r by brute force: the n.l-weighted mean of L with the
// density of l, D(h) / 4, over the l above the horizon.
glm::dvec3 bruteCharlie(const EnvironmentMap& map, const glm::dvec3& n, double alpha) {
  const auto weight = [&](const glm::dvec3& l) {
    const double nDotL = glm::dot(n, l);
    return nDotL <= 0.0 ? 0.0 : nDotL * charlieD(glm::dot(n, glm::normalize(n + l)), alpha);
  };
  EnvironmentMap white = map;
  std::fill(white.rgb.begin(), white.rgb.end(), 1.0f);
  return sphereSum(map, weight) / sphereSum(white, weight).x;
}

TEST(EnvironmentSheen, CharlieLevelsMatchABruteForceIntegral) {
  const EnvironmentMap map = makeMap(512, skyWithSun);
  const PrefilteredEnvironment e = prefilterEnvironment(map, {64, 6, 64});
  const SheenEnvironment sheen = prefilterSheen(e, 256);
  ASSERT_EQ(sheen.size, 32);
  ASSERT_EQ(sheen.levels.size(), 6u);
  double worst = 0.0, worstWrong = 0.0;
  for (int l = 1; l < 6; ++l) {
    const int n = std::max(1, 32 >> l);
    const double roughness = l / 5.0;
    for (int f : {0, 2, 4, 3}) {
      for (const glm::ivec2 ij : {glm::ivec2(n / 2, n / 2), glm::ivec2(0, n - 1)}) {
        const glm::dvec3 dir = cubeTexelDirection(f, centre(ij.x, n), centre(ij.y, n));
        const float* p = &sheen.levels[l][((static_cast<std::size_t>(f) * n + ij.y) * n + ij.x) * 3];
        const glm::dvec3 actual(p[0], p[1], p[2]);
        worst = std::max(worst, relativeError(actual, bruteCharlie(map, dir, roughness * roughness)));
        // The GGX lobe of the same roughness in Charlie's place would be this far off.
        worstWrong = std::max(worstWrong, relativeError(actual, bruteGgx(map, dir, roughness * roughness)));
      }
    }
  }
  std::printf("Charlie levels 1-5 vs brute force: largest relative error %.4f (GGX lobe: %.4f)\n", worst, worstWrong);
  EXPECT_LT(worst, 0.03);
  EXPECT_GT(worstWrong, 0.1);
}

// ---- .hdr files ----

// Radiance RGBE of a value, as make_hdr.py writes it.
std::array<std::uint8_t, 4> rgbe(const glm::vec3& c) {
  const float m = std::max({c.r, c.g, c.b});
  if (m < 1e-32f) return {0, 0, 0, 0};
  int e = 0;
  const float f = std::frexp(m, &e) * 256.0f / m;
  return {static_cast<std::uint8_t>(c.r * f), static_cast<std::uint8_t>(c.g * f), static_cast<std::uint8_t>(c.b * f),
          static_cast<std::uint8_t>(e + 128)};
}

std::string hdrHeader(int width, int height, const std::string& format = "32-bit_rle_rgbe") {
  return "#?RADIANCE\nFORMAT=" + format + "\nEXPOSURE=1.0\n\n-Y " + std::to_string(height) + " +X " +
         std::to_string(width) + "\n";
}

// A test image: smooth ramps, so the run-length encoder finds both runs and dumps.
glm::vec3 pattern(int i, int j) {
  return {0.25f * static_cast<float>(i >> 2), 0.5f + 0.125f * static_cast<float>(j), i < 10 ? 2.0f : 0.0f};
}

std::string flatHdr(int width, int height) {
  std::string out = hdrHeader(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) {
      for (std::uint8_t b : rgbe(pattern(i, j))) out += static_cast<char>(b);
    }
  }
  return out;
}

// New-style run-length scanlines: per channel, runs of 3+ equal bytes as (128 + n, value), the rest as
// (n, bytes...), n <= 127.
std::string rleHdr(int width, int height) {
  std::string out = hdrHeader(width, height);
  for (int j = 0; j < height; ++j) {
    out += {2, 2, static_cast<char>(width >> 8), static_cast<char>(width & 255)};
    for (int c = 0; c < 4; ++c) {
      std::vector<std::uint8_t> bytes;
      bytes.reserve(width);
      for (int i = 0; i < width; ++i) bytes.push_back(rgbe(pattern(i, j))[c]);
      for (std::size_t i = 0; i < bytes.size();) {
        std::size_t run = 1;
        while (i + run < bytes.size() && run < 127 && bytes[i + run] == bytes[i]) ++run;
        if (run >= 3) {
          out += {static_cast<char>(128 + run), static_cast<char>(bytes[i])};
          i += run;
          continue;
        }
        std::size_t dump = 0;
        while (i + dump < bytes.size() && dump < 127 &&
               !(i + dump + 2 < bytes.size() && bytes[i + dump] == bytes[i + dump + 1] &&
                 bytes[i + dump] == bytes[i + dump + 2])) {
          ++dump;
        }
        out += static_cast<char>(dump);
        for (std::size_t k = 0; k < dump; ++k) out += static_cast<char>(bytes[i + k]);
        i += dump;
      }
    }
  }
  return out;
}

std::string refusal(const std::string& bytes, std::uint64_t maxPixels = kMaxEnvironmentPixels) {
  try {
    decodeRadianceHdr(bytes, "env.hdr", maxPixels);
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), "env.hdr");
    return e.what();
  }
  return "accepted";
}

TEST(EnvironmentHdr, DecodesFlatAndRunLengthScanlines) {
  const int w = 40, h = 6;
  const EnvironmentMap flat = decodeRadianceHdr(flatHdr(w, h), "flat.hdr", kMaxEnvironmentPixels);
  const EnvironmentMap rle = decodeRadianceHdr(rleHdr(w, h), "rle.hdr", kMaxEnvironmentPixels);
  ASSERT_EQ(flat.width, w);
  ASSERT_EQ(flat.height, h);
  EXPECT_EQ(flat.rgb, rle.rgb);
  EXPECT_LT(rleHdr(w, h).size(), flatHdr(w, h).size());  // the encoder did encode
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      const glm::vec3 expected = pattern(i, j);  // every value here is exact in RGBE
      for (int c = 0; c < 3; ++c) ASSERT_EQ(flat.rgb[(j * w + i) * 3 + c], expected[c]) << i << "," << j;
    }
  }
}

TEST(EnvironmentHdr, RefusesBadFiles) {
  const std::string flat = flatHdr(40, 6), rle = rleHdr(40, 6);
  EXPECT_NE(refusal("P6\n2 2\n255\n"), "accepted");
  EXPECT_NE(refusal("").find("not a Radiance"), std::string::npos);
  EXPECT_NE(refusal("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n").find("truncated header"), std::string::npos);
  EXPECT_NE(refusal(hdrHeader(4, 4, "32-bit_rle_xyze")).find("unsupported FORMAT"), std::string::npos);
  EXPECT_NE(refusal("#?RADIANCE\n\n-Y 2 +X 2\n" + std::string(16, 'a')).find("no FORMAT"), std::string::npos);
  EXPECT_NE(refusal("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 2 +X 2\n" + std::string(16, 'a')).find("size line"),
            std::string::npos);
  EXPECT_NE(refusal("#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y -2 +X 2\n").find("size line"), std::string::npos);
  EXPECT_NE(refusal(hdrHeader(0, 4)).find("empty"), std::string::npos);
  // Truncated anywhere: flat at the last byte, run-length at a scanline boundary and inside a run.
  EXPECT_NE(refusal(flat.substr(0, flat.size() - 1)).find("truncated pixel data"), std::string::npos);
  const std::size_t payload = hdrHeader(40, 6).size();
  EXPECT_NE(refusal(rle.substr(0, payload + (rle.size() - payload) / 2)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(rle.substr(0, rle.size() - 1)).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(hdrHeader(40, 6)).find("truncated"), std::string::npos);
  // A run count of 0 (stb_image would loop forever) and a run past the scanline's end.
  std::string zero = rle;
  zero[payload + 4] = 0;
  EXPECT_NE(refusal(zero).find("bad run length 0"), std::string::npos);
  std::string overlong = rle;
  overlong[payload + 4] = static_cast<char>(128 + 41);
  EXPECT_NE(refusal(overlong).find("bad run length 41"), std::string::npos);
  std::string wrongWidth = rle;
  wrongWidth[payload + 3] = 41;
  EXPECT_NE(refusal(wrongWidth).find("wrong width"), std::string::npos);
}

TEST(EnvironmentHdr, RefusesDimensionBombsFromTheHeader) {
  // 100000 x 100000 in a 60-byte file: refused from the header, before any allocation.
  EXPECT_NE(
      refusal(hdrHeader(100000, 100000) + "\x02\x02").find("100000 x 100000 pixels is more than the limit of 16777216"),
      std::string::npos);
  // Within the pixel budget but without the data: refused by the scan, before stb_image allocates 200 MB.
  EXPECT_NE(refusal(hdrHeader(4096, 4096) + std::string(100, '\x01')).find("truncated"), std::string::npos);
  EXPECT_NE(refusal(flatHdr(40, 6), std::uint64_t{40} * 6 - 1).find("40 x 6 pixels is more than the limit of 239"),
            std::string::npos);
  EXPECT_EQ(refusal(flatHdr(40, 6), std::uint64_t{40} * 6), "accepted");
  // The file's size budget: readRegularFile refuses a larger file before reading it.
  EXPECT_EQ(maxRadianceHdrBytes(100), 400u + 65536u);
}

TEST(EnvironmentHdr, ClampsToHalfFloatRange) {
  std::string bytes = hdrHeader(8, 1);
  for (int i = 0; i < 8; ++i) bytes += {static_cast<char>(255), 0, static_cast<char>(128), static_cast<char>(255)};
  const EnvironmentMap map = decodeRadianceHdr(bytes, "hot.hdr", kMaxEnvironmentPixels);
  EXPECT_EQ(map.rgb[0], kMaxRadiance);
  EXPECT_EQ(map.rgb[1], 0.0f);
}

TEST(EnvironmentHdr, ReadsOnlyRegularFiles) {
  EXPECT_THROW(readRadianceHdr(QUATVIEW_TEST_OUTPUT_DIR), InputError);
  EXPECT_THROW(readRadianceHdr(outputPath("no_such.hdr")), InputError);
  const std::string path = outputPath("env_pattern.hdr");
  writeFileAtomically(path, rleHdr(40, 6));
  EXPECT_EQ(readRadianceHdr(path).width, 40);
  EXPECT_THROW(readRadianceHdr(path, std::uint64_t{40} * 6 - 1), InputError);
}

// ---- Packing and the baked studio ----

TEST(EnvironmentStudio, Rgb9e5RoundTripsWithinItsPrecision) {
  for (const glm::vec3 c : {glm::vec3(0.0f), glm::vec3(1.0f), glm::vec3(0.2f, 0.5f, 4.0f), glm::vec3(60000, 3, 1e-3f),
                            glm::vec3(1e-6f, 0, 0)}) {
    const glm::vec3 back = unpackRgb9e5(packRgb9e5(c));
    const float largest = std::max({c.r, c.g, c.b});
    for (int k = 0; k < 3; ++k)
      EXPECT_LE(std::abs(back[k] - c[k]), std::max(largest / 512.0f, std::ldexp(1.0f, -25))) << c[k];
  }
  EXPECT_EQ(unpackRgb9e5(packRgb9e5(glm::vec3(1e9f))).r, kMaxRgb9e5);
}

// Writes the studio (equirect and the level-0 cube as a cross) tone-mapped for looking at.
void writeLook(const EnvironmentMap& map, const PrefilteredEnvironment& e) {
  const auto display = [](float v) {
    return static_cast<std::uint8_t>(std::lround(255.0 * std::pow(std::clamp(v / (1.0 + v), 0.0, 1.0), 1 / 2.2)));
  };
  Image equirect(map.width, map.height);
  for (int k = 0; k < map.width * map.height; ++k) {
    for (int c = 0; c < 3; ++c) equirect.rgba[k * 4 + c] = display(map.rgb[k * 3 + c]);
    equirect.rgba[k * 4 + 3] = 255;
  }
  writePng(outputPath("environment_studio_equirect.png"), equirect);
  // Cross: +Y above +Z... as seen from inside: columns -X +Z +X -Z, +Y above and -Y below +Z.
  for (int l : {0, 3}) {
    const int n = e.size >> l;
    Image cross(4 * n, 3 * n);
    const int cell[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};
    for (int f = 0; f < 6; ++f) {
      for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
          // The image shows each face as seen from the centre with +Y up; cubeTexelDirection gives the texel.
          const glm::vec3 v = texel(e, l, f, x, y);
          std::uint8_t* p = cross.pixel(cell[f][0] * n + x, cell[f][1] * n + y);
          p[0] = display(v.r), p[1] = display(v.g), p[2] = display(v.b), p[3] = 255;
        }
      }
    }
    writePng(outputPath("environment_studio_cube" + std::to_string(l) + ".png"), cross);
  }
}

TEST(EnvironmentStudio, BakedIsThePrefilteredStudio) {
  const EnvironmentMap map = studioEnvironmentMap(1024);
  const PrefilteredEnvironment expected = prefilterEnvironment(map, studioPrefilterSettings());
  const std::shared_ptr<const PrefilteredEnvironment> baked = loadEnvironment(EnvironmentSource{});
  ASSERT_TRUE(baked);
  EXPECT_EQ(baked, studioEnvironment());  // decoded once
  ASSERT_EQ(baked->size, expected.size);
  ASSERT_EQ(baked->levels.size(), expected.levels.size());
  for (std::size_t l = 0; l < expected.levels.size(); ++l) {
    ASSERT_EQ(baked->levels[l].size(), expected.levels[l].size());
    for (std::size_t k = 0; k < expected.levels[l].size(); ++k) {
      ASSERT_NEAR(baked->levels[l][k], expected.levels[l][k], expected.levels[l][k] / 256.0f) << l << " " << k;
    }
  }
  for (int k = 0; k < 9; ++k) EXPECT_EQ(baked->irradiance[k], expected.irradiance[k]);
  // Its sheen cube: the prefilter of the same studio with the same sample count.
  const SheenEnvironment expectedSheen = prefilterSheen(expected, studioPrefilterSettings().samples);
  const SheenEnvironment bakedSheen = sheenEnvironment(*baked);
  ASSERT_EQ(bakedSheen.size, expectedSheen.size);
  ASSERT_EQ(bakedSheen.levels.size(), expectedSheen.levels.size());
  for (std::size_t l = 0; l < expectedSheen.levels.size(); ++l) {
    ASSERT_EQ(bakedSheen.levels[l].size(), expectedSheen.levels[l].size());
    for (std::size_t k = 0; k < expectedSheen.levels[l].size(); ++k)
      ASSERT_NEAR(bakedSheen.levels[l][k], expectedSheen.levels[l][k], expectedSheen.levels[l][k] / 256.0f)
          << l << " " << k;
  }
  writeLook(map, *baked);
  // Neutral, and the figures docs/IBL.md gives: E / pi towards the key, the fill, the floor, behind.
  for (const glm::vec3 n : {glm::vec3(-0.55f, 0.65f, 0.55f), glm::vec3(0.8f, 0.1f, 0.6f), glm::vec3(0, -1, 0),
                            glm::vec3(0, 0, -1), glm::vec3(0, 0, 1)}) {
    const glm::vec3 e = evaluateIrradiance(baked->irradiance, glm::normalize(n));
    EXPECT_EQ(e.r, e.g);
    EXPECT_EQ(e.g, e.b);
    std::printf("studio E/pi at (%5.2f %5.2f %5.2f): %.3f\n", n.x, n.y, n.z, e.r);
  }
}

TEST(EnvironmentLoad, NoneIsNoLight) { EXPECT_EQ(loadEnvironment(EnvironmentSource::none()), nullptr); }

// ---- The cache ----

class EnvironmentCache : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = outputPath("environment_cache_" + std::to_string(::getpid()));
    std::system(("rm -rf '" + dir_ + "'").c_str());
    hdr_ = outputPath("env_sky.hdr");
    std::string bytes = hdrHeader(64, 32);
    const EnvironmentMap map = makeMap(64, skyWithSun);
    for (std::size_t k = 0; k < map.rgb.size(); k += 3) {
      for (std::uint8_t b : rgbe({map.rgb[k], map.rgb[k + 1], map.rgb[k + 2]})) bytes += static_cast<char>(b);
    }
    writeFileAtomically(hdr_, bytes);
    options_.cacheDir = dir_ + "/nested/quatview";
    options_.settings = {16, 4, 32};
    cacheFile_ = options_.cacheDir + "/" +
                 environmentCacheFileName(environmentCacheKey(readRegularFile(hdr_, 1 << 20), options_.settings));
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  std::string dir_, hdr_, cacheFile_;
  EnvironmentLoadOptions options_;
};

bool same(const PrefilteredEnvironment& a, const PrefilteredEnvironment& b) {
  return a.size == b.size && a.levels == b.levels && a.irradiance == b.irradiance;
}

TEST_F(EnvironmentCache, WritesThenReuses) {
  const auto first = loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_);
  ASSERT_TRUE(first);
  const std::string written = readRegularFile(cacheFile_, 1 << 24);  // made, folders and all
  EXPECT_EQ(written.size(), environmentCacheBytes(options_.settings));
  // Reused: a valid cache file with a marker in it is what the next load returns.
  PrefilteredEnvironment marked = *first;
  marked.irradiance[0] = glm::vec3(42.0f);
  const std::uint64_t key = environmentCacheKey(readRegularFile(hdr_, 1 << 20), options_.settings);
  writeFileAtomically(cacheFile_, encodeEnvironmentCache(marked, options_.settings, key));
  EXPECT_EQ(loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_)->irradiance[0], glm::vec3(42.0f));
  // Other settings are another file.
  EnvironmentLoadOptions other = options_;
  other.settings.samples = 16;
  EXPECT_NE(loadEnvironment(EnvironmentSource::hdrFile(hdr_), other)->irradiance[0], glm::vec3(42.0f));
}

TEST_F(EnvironmentCache, CorruptOrTruncatedFilesAreIgnoredAndRewritten) {
  const auto computed = loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_);
  const std::string good = readRegularFile(cacheFile_, 1 << 24);
  for (const std::size_t flip : {std::size_t{3}, std::size_t{9}, good.size() / 2, good.size() - 1}) {
    std::string bad = good;
    bad[flip] = static_cast<char>(bad[flip] ^ 0x10);
    writeFileAtomically(cacheFile_, bad);
    EXPECT_TRUE(same(*loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_), *computed)) << flip;
    EXPECT_EQ(readRegularFile(cacheFile_, 1 << 24), good) << flip;
  }
  for (const std::size_t size : {std::size_t{0}, good.size() - 1}) {
    writeFileAtomically(cacheFile_, good.substr(0, size));
    EXPECT_TRUE(same(*loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_), *computed));
    EXPECT_EQ(readRegularFile(cacheFile_, 1 << 24), good);
  }
  writeFileAtomically(cacheFile_, good + "x");  // too long: refused by the read budget
  EXPECT_TRUE(same(*loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_), *computed));
  EXPECT_EQ(readRegularFile(cacheFile_, 1 << 24), good);
  // A NaN with a matching checksum is still refused (decoded values are never trusted).
  PrefilteredEnvironment poisoned = *computed;
  poisoned.levels[1][5] = std::nanf("");
  const std::uint64_t key = environmentCacheKey(readRegularFile(hdr_, 1 << 20), options_.settings);
  EXPECT_FALSE(
      decodeEnvironmentCache(encodeEnvironmentCache(poisoned, options_.settings, key), options_.settings, key));
  poisoned.levels[1][5] = -1.0f;
  EXPECT_FALSE(
      decodeEnvironmentCache(encodeEnvironmentCache(poisoned, options_.settings, key), options_.settings, key));
  EXPECT_TRUE(decodeEnvironmentCache(good, options_.settings, key));
  EXPECT_FALSE(decodeEnvironmentCache(good, options_.settings, key + 1));
}

TEST_F(EnvironmentCache, UnwritableFolderJustComputes) {
  writeFileAtomically(dir_ + "_file", "x");  // a folder that cannot be made: its parent is a file
  options_.cacheDir = dir_ + "_file/quatview";
  const auto e = loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_);
  EXPECT_TRUE(e);
  struct stat status {};
  EXPECT_NE(::stat(options_.cacheDir.c_str(), &status), 0);
  std::remove((dir_ + "_file").c_str());
  // A directory where the cache file would be: still computed, nothing removed.
  options_.cacheDir = dir_;
  ASSERT_TRUE(makeCacheDirectories(
      dir_ + "/" + environmentCacheFileName(environmentCacheKey(readRegularFile(hdr_, 1 << 20), options_.settings))));
  EXPECT_TRUE(same(*loadEnvironment(EnvironmentSource::hdrFile(hdr_), options_), *e));
}

TEST(EnvironmentCacheDir, FollowsXdg) {
  const char* savedXdg = std::getenv("XDG_CACHE_HOME");
  const char* savedHome = std::getenv("HOME");
  const std::string xdg = savedXdg ? savedXdg : "", home = savedHome ? savedHome : "";
  ::setenv("XDG_CACHE_HOME", "/tmp/xdg", 1);
  ::setenv("HOME", "/home/someone", 1);
  EXPECT_EQ(environmentCacheDir(), "/tmp/xdg/quatview");
  ::setenv("XDG_CACHE_HOME", "relative", 1);  // invalid by the XDG spec: ignored
  EXPECT_EQ(environmentCacheDir(), "/home/someone/.cache/quatview");
  ::unsetenv("XDG_CACHE_HOME");
  ::unsetenv("HOME");
  EXPECT_EQ(environmentCacheDir(), "");
  if (savedXdg) ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
  if (savedHome) ::setenv("HOME", home.c_str(), 1);
}

}  // namespace
}  // namespace quatview
