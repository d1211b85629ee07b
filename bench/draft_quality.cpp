// How much a window's draft frame (FrameQuality::Draft: one sample, the drag-time shading, the coarser
// index lists of draft_mesh.h) loses against the full frame drawn at the draft's own size, and what it
// costs. For each model, over 12 orientations: PSNR of the lit pictures over the pixels either covers,
// the silhouette IoU (alpha >= 128, on background none), the triangles each draws and the mean draft
// time (render + glFinish), and the first draft's (which makes the coarser lists). The row "whole" draws the same model
// with every primitive cut into pieces of at most kDraftMinTriangles triangles, which a draft draws whole: the draft's
// shading and sample count alone, and what a draft of the full mesh costs. Prints a Markdown table; PNGs of the first
// orientation go to OUT_DIR when given. usage: draft_quality_bench [--size WxH] [--out OUT_DIR] MODEL...
#include <glad/gl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/rotation.h"
#include "gltf/gltf_loader.h"
#include "host/offscreen_host.h"
#include "ibl/environment.h"
#include "image/png.h"
#include "render/draft_mesh.h"
#include "render/renderer.h"

namespace {

using namespace quatview;

struct Measure {
  double psnr = 0, iou = 0, draftMs = 0, firstMs = 0;  // firstMs: the first draft, which makes the lists
  std::size_t fullTriangles = 0, draftTriangles = 0;
};

bool covered(const Image& image, int x, int y) { return image.pixel(x, y)[3] >= 128; }

// PSNR (dB, 8-bit RGB) over the pixels either image covers, and the IoU of their coverage.
void compare(const Image& draft, const Image& full, double& squared, std::size_t& samples, std::size_t& both,
             std::size_t& either) {
  for (int y = 0; y < full.height; ++y)
    for (int x = 0; x < full.width; ++x) {
      const bool a = covered(draft, x, y), b = covered(full, x, y);
      both += a && b;
      either += a || b;
      if (!a && !b) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = double(draft.pixel(x, y)[c]) - double(full.pixel(x, y)[c]);
        squared += d * d;
      }
      samples += 3;
    }
}

// The model turned 12 ways: axes on a golden-angle spiral, angles stepping through the turn.
glm::quat orientation(int k) {
  const double z = 1.0 - (2.0 * k + 1.0) / 12.0, r = std::sqrt(1.0 - z * z), a = 2.399963 * k;
  const glm::vec3 axis(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), static_cast<float>(z));
  return rotationFromAxisAngle(axis, static_cast<float>(0.5 + 0.47 * k));
}

Measure measure(Renderer& renderer, const Scene& scene, int width, int height, const std::string& png) {
  renderer.setScene(scene);
  ViewSettings view;
  view.backgroundKind = BackgroundKind::None;
  Measure m;
  double squared = 0, ms = 0;
  std::size_t samples = 0, both = 0, either = 0;
  renderer.render(view, width, height);  // compiles the full frame's variants
  const auto first = std::chrono::steady_clock::now();
  renderer.render(view, width, height, FrameQuality::Draft);  // makes the draft lists, compiles the draft variant
  glFinish();
  m.firstMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - first).count();
  for (int k = 0; k < 12; ++k) {
    view.orientation = orientation(k);
    renderer.render(view, width, height);
    m.fullTriangles = renderer.stats().trianglesDrawn;
    const Image full = renderer.readPixels();
    const auto start = std::chrono::steady_clock::now();
    renderer.render(view, width, height, FrameQuality::Draft);
    glFinish();
    ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    m.draftTriangles = renderer.stats().trianglesDrawn;
    const Image draft = renderer.readPixels();
    compare(draft, full, squared, samples, both, either);
    if (k == 0 && !png.empty()) {
      writePng(png + ".full.png", full);
      writePng(png + ".draft.png", draft);
    }
  }
  const double rmse = std::sqrt(squared / static_cast<double>(samples ? samples : 1));
  m.psnr = rmse > 0 ? 20.0 * std::log10(255.0 / rmse) : INFINITY;
  m.iou = either ? static_cast<double>(both) / static_cast<double>(either) : 1.0;
  m.draftMs = ms / 12;
  return m;
}

// The scene with every triangle primitive cut into pieces a draft draws whole.
Scene inPieces(const Scene& scene) {
  Scene out = scene;
  for (Mesh& mesh : out.meshes) {
    std::vector<Primitive> pieces;
    for (const Primitive& p : mesh.primitives) {
      if (p.mode != PrimitiveMode::Triangles || p.indices.size() / 3 <= kDraftMinTriangles) {
        pieces.push_back(p);
        continue;
      }
      for (std::size_t first = 0; first < p.indices.size(); first += kDraftMinTriangles * 3) {
        Primitive piece = p;
        const std::size_t end = std::min(p.indices.size(), first + kDraftMinTriangles * 3);
        piece.indices.assign(p.indices.begin() + static_cast<std::ptrdiff_t>(first),
                             p.indices.begin() + static_cast<std::ptrdiff_t>(end));
        pieces.push_back(std::move(piece));
      }
    }
    mesh.primitives = std::move(pieces);
  }
  return out;
}

void row(const char* model, const char* what, const Measure& m) {
  std::printf("| %s | %s | %zu | %zu | %.2f dB | %.4f | %.2f ms | %.0f ms |\n", model, what, m.fullTriangles,
              m.draftTriangles, m.psnr, m.iou, m.draftMs, m.firstMs);
}

}  // namespace

int main(int argc, char** argv) {
  int width = 640, height = 360;
  std::string out;
  std::vector<std::string> models;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--size") == 0 && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2) return 2;
    } else if (std::strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
      out = argv[++i];
    } else {
      models.emplace_back(argv[i]);
    }
  }
  if (models.empty()) {
    std::fprintf(stderr, "usage: %s [--size WxH] [--out OUT_DIR] MODEL...\n", argv[0]);
    return 2;
  }
  const auto host = createOsmesaHost();
  Renderer renderer(host->loader());
  renderer.setEnvironment(studioEnvironment());
  std::printf("draft against the full frame at %dx%d, 12 orientations\n\n", width, height);
  std::printf("| model | draft | triangles | drawn | PSNR (covered) | silhouette IoU | draft time | first draft |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& model : models) {
    const LoadedScene loaded = loadGltf(model);
    const std::string name = model.substr(model.find_last_of('/') + 1);
    const std::string png = out.empty() ? "" : out + "/" + name.substr(0, name.find_last_of('.'));
    row(name.c_str(), "coarse", measure(renderer, loaded.scene, width, height, png));
    const Scene pieces = inPieces(loaded.scene);
    row(name.c_str(), "whole", measure(renderer, pieces, width, height, png.empty() ? "" : png + ".whole"));
  }
  return 0;
}
