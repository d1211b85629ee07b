// Where a sequence's time goes: the same turntable frames drawn in one context three ways, alternating
// in rounds, so that noise hits each alike: draw only (render + glFinish), draw and read back
// (readPixels: wait, glReadPixels, flip), and the sequence itself (read back, PNG encoded on the other
// core by the PngWriteQueue). Prints wall and process CPU per frame (ms) as a Markdown table.
// usage: sequence_rate_bench MODEL FRAMES SIZE OUT_DIR [ROUNDS]
#include <glad/gl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "core/rotation.h"
#include "gltf/gltf_loader.h"
#include "host/offscreen_host.h"
#include "ibl/environment.h"
#include "image/png_write_queue.h"
#include "render/renderer.h"

namespace {

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quatview;
  if (argc < 5) {
    std::fprintf(stderr, "usage: %s MODEL FRAMES SIZE OUT_DIR [ROUNDS]\n", argv[0]);
    return 2;
  }
  const std::string model = argv[1], out = argv[4];
  const int frames = std::atoi(argv[2]), size = std::atoi(argv[3]), rounds = argc > 5 ? std::atoi(argv[5]) : 5;
  const auto host = createOsmesaHost();
  Renderer renderer(host->loader());
  const LoadedScene loaded = loadGltf(model);
  renderer.setScene(loaded.scene);
  renderer.setEnvironment(studioEnvironment());
  ViewSettings view;
  const auto draw = [&](int k) {
    view.orientation = rotationFromAxisAngle(glm::vec3(0, 1, 0), static_cast<float>(2.0 * M_PI * k / frames));
    renderer.render(view, size, size);
  };
  const char* names[] = {"draw only (render + glFinish)", "draw + read back", "sequence (read back + PNG queue)"};
  std::vector<double> wall[3], cpu[3];
  for (int round = 0; round <= rounds; ++round) {  // round 0 warms up (shader variants, caches)
    for (int mode = 0; mode < 3; ++mode) {
      PngWriteQueue queue;
      const double cpu0 = processCpuSeconds();
      const auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < frames; ++k) {
        draw(k);
        if (mode == 0) glFinish();
        if (mode == 1) renderer.readPixels();
        if (mode == 2) queue.push(out + "/frame_" + std::to_string(k) + ".png", renderer.readPixels());
      }
      for (const auto& written : queue.takeWritten(true))
        if (written.error) std::rethrow_exception(written.error);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (round == 0) continue;
      wall[mode].push_back(seconds * 1000 / frames);
      cpu[mode].push_back((processCpuSeconds() - cpu0) * 1000 / frames);
    }
  }
  std::printf("| %d frames %dx%d, %d rounds | median wall ms/frame | frames/s | CPU ms/frame | vs draw only |\n",
              frames, size, size, rounds);
  std::printf("|---|---:|---:|---:|---:|\n");
  for (int mode = 0; mode < 3; ++mode)
    std::printf("| %s | %.2f | %.1f | %.2f | %.2f |\n", names[mode], median(wall[mode]), 1000 / median(wall[mode]),
                median(cpu[mode]), median(wall[0]) / median(wall[mode]));
  return 0;
}
