// Rotation properties that need no reference image, rendered in-process on OSMesa: q and -q give the
// same bytes, a full turn gives the start, an orthographic turn about the view axis is a 2D rotation
// of the image, normals show R n, and the orientation read back from the pixels (Horn) is the one
// asked for. docs/TESTING.md explains why each proves what it proves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <random>

#include "core/rotation.h"
#include "gltf/gltf_loader.h"
#include "host/offscreen_host.h"
#include "image/compare.h"
#include "render/renderer.h"
#include "test_backend.h"
#include "verify/pixel_orientation.h"

using namespace quatview;

namespace {

const std::string kAxes = QUATVIEW_ASSETS_DIR "/quatview_axes.gltf";
const std::string kModels = QUATVIEW_MODELS_DIR;

// One context and one renderer for the whole test binary.
class Offscreen {
 public:
  static Offscreen& get() {
    static Offscreen instance;
    return instance;
  }
  const Scene& load(const std::string& path) {
    if (path != path_) {
      scene_ = loadGltf(path).scene;
      renderer_->setScene(scene_);
      path_ = path;
    }
    return scene_;
  }
  Image render(const ViewSettings& view, int size) {
    renderer_->render(view, size, size);
    return renderer_->readPixels();
  }
  MeasuredFrame measure(const ViewSettings& view, int size) { return renderer_->renderMeasured(view, size, size); }

 private:
  Offscreen() : host_(test::createTestHost()), renderer_(std::make_unique<Renderer>(host_->loader())) {}
  std::unique_ptr<OffscreenHost> host_;
  std::unique_ptr<Renderer> renderer_;
  Scene scene_;
  std::string path_;
};

ViewSettings at(const glm::quat& q, Projection projection = Projection::Perspective, Shading shading = Shading::Lit) {
  ViewSettings view;
  view.orientation = q;
  view.projection = projection;
  view.shading = shading;
  view.background = glm::vec3(0.0f);
  return view;
}

glm::quat randomRotation(std::mt19937& random) {
  std::normal_distribution<float> normal;
  return glm::normalize(glm::quat(normal(random), normal(random), normal(random), normal(random)));
}

// The image turned by `degrees` counter-clockwise about its centre, each pixel taken from the
// nearest source pixel centre (exact for quarter turns, which move centres onto centres); pixels
// whose source falls outside are black.
Image rotated2d(const Image& image, double degrees) {
  Image out(image.width, image.height);
  const double a = degrees * M_PI / 180, c = std::cos(a), s = std::sin(a);
  const double cx = image.width / 2.0, cy = image.height / 2.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      // Counter-clockwise on screen (y down): the source is the target turned back.
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const int ix = static_cast<int>(std::floor(c * dx - s * dy + cx));
      const int iy = static_cast<int>(std::floor(s * dx + c * dy + cy));
      if (ix < 0 || iy < 0 || ix >= image.width || iy >= image.height) continue;
      std::copy(image.pixel(ix, iy), image.pixel(ix, iy) + 4, out.pixel(x, y));
    }
  return out;
}

// Pixels that differ, ignoring those next to a silhouette edge of either image (the rasteriser's
// fill rule is not symmetric under rotation, so edge pixels may go either way).
std::size_t interiorDifferences(const Image& a, const Image& b) {
  const auto edge = [](const Image& im, int x, int y) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = std::clamp(x + dx, 0, im.width - 1), ny = std::clamp(y + dy, 0, im.height - 1);
        if (std::memcmp(im.pixel(nx, ny), im.pixel(x, y), 4) != 0) return true;
      }
    return false;
  };
  std::size_t count = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (std::memcmp(a.pixel(x, y), b.pixel(x, y), 4) != 0 && !edge(a, x, y) && !edge(b, x, y)) ++count;
  return count;
}

// Zeroes everything outside the inscribed circle.
void keepInscribedCircle(Image& image) {
  const double r = image.width / 2.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (std::hypot(x + 0.5 - r, y + 0.5 - r) > r - 1) std::fill(image.pixel(x, y), image.pixel(x, y) + 4, 0);
}

}  // namespace

TEST(RotationProperties, MinusQRendersTheSameBytes) {
  Offscreen& gl = Offscreen::get();
  std::mt19937 random(7);
  for (const std::string& model : {kAxes, kModels + "/hierarchy_textured.gltf"}) {
    gl.load(model);
    for (int i = 0; i < 5; ++i) {
      const glm::quat q = randomRotation(random);
      EXPECT_EQ(gl.render(at(q), 128).rgba, gl.render(at(-q), 128).rgba) << model << " " << formatWxyz(q);
    }
  }
}

TEST(RotationProperties, FullTurnReturnsTheStartImage) {
  Offscreen& gl = Offscreen::get();
  gl.load(kAxes);
  const glm::quat start = rotationFromAxisAngle({1, 2, 3}, 0.7f);
  const Image reference = gl.render(at(start), 256);
  for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(-2, 1, 5)}) {
    const glm::quat turned = rotationFromAxisAngle(axis, 2 * static_cast<float>(M_PI)) * start;
    const CompareResult r = compareImages(gl.render(at(turned), 256), reference);
    EXPECT_TRUE(r.matches) << "axis " << axis.x << "," << axis.y << "," << axis.z << ": " << formatCompareResult(r, {});
  }
}

TEST(RotationProperties, QuarterTurnsAboutTheViewAxisPermuteThePixels) {
  Offscreen& gl = Offscreen::get();
  gl.load(kAxes);
  const glm::quat start = rotationFromAxisAngle({1, 1, 0}, 0.6f);
  for (Shading shading : {Shading::Silhouette, Shading::Unlit}) {
    const Image first = gl.render(at(start, Projection::Orthographic, shading), 256);
    for (int quarter = 1; quarter <= 3; ++quarter) {
      const glm::quat turned = rotationFromAxisAngle({0, 0, 1}, static_cast<float>(quarter * M_PI / 2)) * start;
      const Image image = gl.render(at(turned, Projection::Orthographic, shading), 256);
      // A turn about +Z (towards the viewer) is counter-clockwise on screen.
      EXPECT_EQ(interiorDifferences(image, rotated2d(first, 90.0 * quarter)), 0u) << quarter * 90 << " degrees";
    }
  }
}

// The coverage of a single-sampled measuring pass as an image: white where a surface point is.
Image coverage(const MeasuredFrame& frame) {
  Image mask(frame.coordinates.width, frame.coordinates.height);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      std::fill(mask.pixel(x, y), mask.pixel(x, y) + 4, frame.coordinates.pixel(x, y)[3] > 0 ? 255 : 0);
  return mask;
}

TEST(RotationProperties, AnyTurnAboutTheViewAxisIsA2dRotationInsideTheCircle) {
  // Single-sampled coverage (no antialiasing to resample): rotated by nearest pixel, every pixel
  // inside the inscribed circle must agree except those within a pixel of an edge, where a pixel
  // centre can fall on either side; the same image turned 2 degrees further must not.
  Offscreen& gl = Offscreen::get();
  gl.load(kAxes);
  const glm::quat start = rotationFromAxisAngle({1, -1, 0.5f}, 0.9f);
  const Image first = coverage(gl.measure(at(start, Projection::Orthographic), 512));
  for (double degrees : {17.0, 45.0, 123.0, 301.5}) {
    const glm::quat turned = rotationFromAxisAngle({0, 0, 1}, static_cast<float>(glm::radians(degrees))) * start;
    Image image = coverage(gl.measure(at(turned, Projection::Orthographic), 512));
    Image expected = rotated2d(first, degrees);
    Image wrong = rotated2d(first, degrees + 2);
    for (Image* im : {&image, &expected, &wrong}) keepInscribedCircle(*im);
    EXPECT_EQ(interiorDifferences(image, expected), 0u) << degrees << " degrees";
    // The check fails for a wrong angle: here 2 degrees moves the edges by up to 7 pixels.
    const std::size_t wrongPixels = interiorDifferences(image, wrong);
    std::cout << degrees << " + 2 degrees: " << wrongPixels << " interior pixels differ\n";
    EXPECT_GT(wrongPixels, 20u) << degrees << " + 2 degrees";
  }
}

TEST(RotationProperties, NormalsShowTheRotatedFaceNormal) {
  Offscreen& gl = Offscreen::get();
  const Scene& scene = gl.load(kAxes);
  std::mt19937 random(11);
  for (int i = 0; i < 8; ++i) {
    // Turns of up to 60 degrees keep the +Z face towards the camera, so that its centre is visible.
    std::uniform_real_distribution<float> uniform(-1.0f, 1.0f);
    const glm::vec3 axis(uniform(random), uniform(random), uniform(random));
    const glm::quat q = rotationFromAxisAngle(axis, glm::radians(60.0f) * (uniform(random) + 1) / 2);
    const ViewSettings view = at(q, Projection::Orthographic, Shading::Normals);
    const Image image = gl.render(view, 256);
    // Find a pixel of the +Z face's interior from the coordinates pass (z = 0.3, away from the arrow
    // and the edges), so no other part of the model can be what the pixel shows.
    const MeasuredFrame frame = gl.measure(view, 256);
    const glm::vec3 size = scene.framing.bounds.max - scene.framing.bounds.min;
    int found = -1;
    for (int k = 0; k < 256 * 256 && found < 0; ++k) {
      const float* c = frame.coordinates.pixel(k % 256, k / 256);
      const glm::vec3 p = scene.framing.bounds.min + glm::vec3(c[0], c[1], c[2]) * size;
      if (c[3] == 1.0f && std::abs(p.z - 0.3f) < 1e-4f && p.x > -0.45f && p.x < -0.15f && p.y > -0.35f && p.y < -0.15f)
        found = k;
    }
    ASSERT_GE(found, 0) << "the +Z face is not visible at " << formatWxyz(q);
    const std::uint8_t* p = image.pixel(found % 256, found / 256);
    const glm::vec3 n = glm::vec3(p[0], p[1], p[2]) / 255.0f * 2.0f - 1.0f;
    const glm::vec3 expected = q * glm::vec3(0, 0, 1);
    EXPECT_NEAR(n.x, expected.x, 2.5f / 255) << formatWxyz(q);
    EXPECT_NEAR(n.y, expected.y, 2.5f / 255);
    EXPECT_NEAR(n.z, expected.z, 2.5f / 255);
  }
}

TEST(RotationProperties, OrientationReadBackFromThePixels) {
  Offscreen& gl = Offscreen::get();
  std::mt19937 random(2024);
  double largest = 0;
  for (const std::string& model : {kAxes, kModels + "/hierarchy_textured.gltf", kModels + "/letter_f.glb"}) {
    const Scene& scene = gl.load(model);
    for (Projection projection : {Projection::Perspective, Projection::Orthographic}) {
      const PixelCamera camera = framingPixelCamera(scene.framing, 192, 192, projection);
      for (int i = 0; i < 25; ++i) {
        const glm::quat q = randomRotation(random);
        const MeasuredFrame frame = gl.measure(at(q, projection), 192);
        const PixelOrientation measured = orientationFromPixels(frame.coordinates, frame.depth, camera);
        const double error = glm::degrees(static_cast<double>(angleBetween(glm::quat(measured.rotation), q)));
        largest = std::max(largest, error);
        EXPECT_LT(error, 0.05) << model << " " << formatWxyz(q);
        // A wrong answer is reported as wrong: the same pixels against a request off by 0.5 degree.
        const glm::quat wrong = rotationFromAxisAngle({0.3f, 1, -0.4f}, glm::radians(0.5f)) * q;
        EXPECT_GT(glm::degrees(static_cast<double>(angleBetween(glm::quat(measured.rotation), wrong))), 0.45);
      }
    }
  }
  std::cout << "largest orientation error read back from the pixels: " << largest << " degrees\n";
  RecordProperty("largest_error_degrees", std::to_string(largest));
}
