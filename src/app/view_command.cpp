// `quatview view`: the window, its event loop, record and replay, screenshots and frame timing.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numeric>

#include <chrono>

#include "app/commands.h"
#include "app/hud.h"
#include "app/keyframe_file.h"
#include "app/recording.h"
#include "app/viewer.h"
#include "core/error.h"
#include "core/rotation.h"
#include "host/window_host.h"
#include "image/image.h"
#include "scene/gltf_loader.h"
#include "verify/pixel_orientation.h"

namespace quatview {
namespace {

using Clock = std::chrono::steady_clock;

std::string modelName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// The first free quatview_screenshot_NNNN.png in the working folder.
std::string nextScreenshotPath() {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "quatview_screenshot_%04d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
}

// Frame times of the frames drawn, in milliseconds.
class FrameTimes {
 public:
  void add(double ms) { all_.push_back(ms); }
  double recentMean() const {  // over the last 60 frames, for the HUD
    const std::size_t n = std::min<std::size_t>(all_.size(), 60);
    return n ? std::accumulate(all_.end() - static_cast<std::ptrdiff_t>(n), all_.end(), 0.0) / static_cast<double>(n)
             : 0;
  }
  std::string summary() const {
    if (all_.empty()) return "frames: 0";
    std::vector<double> sorted = all_;
    std::sort(sorted.begin(), sorted.end());
    const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / static_cast<double>(sorted.size());
    const std::size_t p99 =
        std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size())));
    char text[160];
    std::snprintf(text, sizeof text, "frames: %zu, mean frame time: %.3f ms, 99th percentile: %.3f ms, max: %.3f ms",
                  sorted.size(), mean, sorted[p99], sorted.back());
    return text;
  }

 private:
  std::vector<double> all_;
};

// The HUD's self-check: a small coordinates pass, and Horn's method on its pixels, whenever the
// orientation changed since the last one.
void measureOrientation(Renderer& renderer, const Scene& scene, const ViewSettings& view, HudInfo& info) {
  constexpr int kSize = 128;
  if (info.recovered && info.measuredFor == view.orientation) return;
  ViewSettings fitted = view;  // the pixels are read with the fitted camera
  fitted.zoom = 1.0f;
  fitted.pan = glm::vec2(0.0f);
  const MeasuredFrame frame = renderer.renderMeasured(fitted, kSize, kSize);
  try {
    const PixelCamera camera{scene.bounds, scene.boundingSphere, view.projection, 1.0f, glm::vec2(0.0f)};
    const glm::quat recovered(orientationFromPixels(frame.coordinates, frame.depth, camera).rotation);
    info.recovered = recovered;
    info.recoveredErrorDegrees = glm::degrees(static_cast<double>(angleBetween(recovered, view.orientation)));
  } catch (const std::invalid_argument&) {  // nothing on screen to measure (an empty scene)
    info.recovered.reset();
  }
  info.measuredFor = view.orientation;
}

}  // namespace

int runView(const ViewOptions& options) {
  // Everything that can be wrong with the input is found before a window opens.
  std::optional<InputRecording> replay;
  if (!options.replay.empty()) replay = readRecording(options.replay);
  std::string modelPath = options.model.empty() ? defaultModelPath() : options.model;
  LoadedScene loaded = loadModelWithWarnings(modelPath);
  // Ctrl+S writes the track back where it came from (a new file when --keyframes names none yet).
  const std::string keyframesPath = options.keyframes.empty() ? "quatview_keyframes.json" : options.keyframes;
  std::optional<KeyframeTrack> startTrack;
  if (!options.keyframes.empty() && std::filesystem::exists(options.keyframes)) {
    std::vector<std::string> warnings;
    startTrack = readKeyframes(options.keyframes, warnings);
    for (const std::string& w : warnings) printWarning(options.keyframes, w);
  }

  const int width = replay ? replay->width : options.width;
  const int height = replay ? replay->height : options.height;
  WindowHost window(width, height, "quatview - " + modelName(modelPath), /*vsync=*/!options.benchmark);
  Renderer renderer(window.loader());
  renderer.setScene(loaded.scene);
  Hud hud(window.handle());

  const glm::ivec2 windowSize = window.windowSize();
  ViewerController viewer(options.view, windowSize.x, windowSize.y);
  if (startTrack) viewer.setTrack(std::move(*startTrack));
  auto lastFrameStart = Clock::now();
  InputRecording recording{windowSize.x, windowSize.y, {}};
  std::size_t nextReplayed = 0;
  std::uint64_t frame = 0;
  bool redraw = true;
  bool replayDone = !replay;
  std::string loadError;
  FrameTimes frameTimes;
  HudInfo info;
  info.showStats = options.hud;

  while (!window.shouldClose()) {
    const bool replaying = replay && nextReplayed < replay->events.size();
    // Idle, or minimised (nothing can be drawn): no CPU until something happens. A replay goes on.
    const bool busy = redraw || replaying || viewer.playing();
    if (busy && (replaying || !window.iconified()))
      window.pollEvents();
    else
      window.waitEvents();
    if (window.takeRefreshRequest()) redraw = true;

    std::vector<InputEvent> events = window.takeEvents();
    const auto now = Clock::now();
    if (viewer.playing() && (!replay || replayDone)) {
      // The animation's clock, as an event so that recordings replay it exactly. A stall (a dragged
      // window, a breakpoint) does not jump the animation by more than 0.1 s.
      InputEvent tick;
      tick.type = InputType::Tick;
      tick.seconds = std::min(std::chrono::duration<double>(now - lastFrameStart).count(), 0.1);
      events.push_back(tick);
    }
    lastFrameStart = now;
    if (replay && !replayDone) {
      // Recorded input replaces live input until the recording ends.
      events.clear();
      while (nextReplayed < replay->events.size() && replay->events[nextReplayed].frame <= frame) {
        const InputEvent& e = replay->events[nextReplayed++];
        if (e.type == InputType::Resize) window.setWindowSize(e.width, e.height);
        events.push_back(e);
      }
    }
    const bool live = !replay || replayDone;
    for (InputEvent& e : events) {
      e.frame = frame;
      if (!options.record.empty()) recording.events.push_back(e);
      const bool changed = viewer.handle(e, live && hud.wantsMouse(), live && hud.wantsKeyboard());
      // The HUD reacts to any live input (hover, typing), so any live event redraws.
      redraw = redraw || changed || live;
    }
    for (const std::string& path : viewer.takeDroppedPaths()) {
      try {
        LoadedScene next = loadModelWithWarnings(path);
        loaded = std::move(next);
        renderer.setScene(loaded.scene);
        modelPath = path;
        viewer.resetFraming();
        info.recovered.reset();  // measure the new model
        window.setTitle("quatview - " + modelName(modelPath));
        loadError.clear();
      } catch (const InputError& e) {  // the current model stays
        loadError = e.what();
        std::cerr << "quatview: error: " << loadError << "\n";
      }
      redraw = true;
    }
    if (viewer.takeSaveKeyframesRequest()) {
      if (viewer.track().empty()) {
        std::cerr << "quatview: warning: no keyframes to save (K adds one)\n";
      } else {
        writeKeyframes(keyframesPath, viewer.track());
        std::cout << "keyframes: " << keyframesPath << std::endl;
      }
    }
    if (viewer.takeQuitRequest()) break;

    const bool lastReplayedFrame = replay && !replayDone && nextReplayed == replay->events.size();
    // A replay draws every frame, minimised or not, so that its frame count stays the recording's.
    const bool replayFrame = replaying || lastReplayedFrame;
    if ((redraw || replayFrame) && (replayFrame || !window.iconified())) {
      const auto start = Clock::now();
      const glm::ivec2 framebuffer = window.framebufferSize();
      renderer.render(viewer.view(), framebuffer.x, framebuffer.y);
      renderer.present(framebuffer.x, framebuffer.y);
      info.modelName = modelName(modelPath);
      info.triangles = loaded.scene.drawnTriangleCount();
      info.frameMilliseconds = frameTimes.recentMean();
      info.constraintAxis = viewer.constraintAxis();
      info.error = loadError;
      if (options.hud && !options.benchmark) measureOrientation(renderer, loaded.scene, viewer.view(), info);
      info.showHelp = viewer.helpVisible();
      info.track = &viewer.track();
      info.playTime = viewer.playTime();
      info.playing = viewer.playing();
      const HudActions actions = hud.draw(info, viewer.view().orientation);
      if (actions.typedOrientation) viewer.setOrientation(*actions.typedOrientation);
      if (actions.jumpToKey) viewer.jumpToKey(*actions.jumpToKey);
      redraw = actions.typedOrientation || actions.jumpToKey;
      window.swapBuffers();
      frameTimes.add(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
      ++frame;
    }
    if (viewer.takeScreenshotRequest()) {
      const std::string path = nextScreenshotPath();
      writeImageOrThrow(path, renderer.readPixels());
      std::cout << "screenshot: " << path << std::endl;
    }
    if (lastReplayedFrame) {
      replayDone = true;
      if (options.benchmark || !options.screenshot.empty()) break;
    }
    if (!replay && !options.screenshot.empty() && frame > 0) break;  // one frame, saved below
  }

  if (!options.screenshot.empty()) {
    writeImageOrThrow(options.screenshot, renderer.readPixels());
    std::cout << "screenshot: " << options.screenshot << "\n";
  }
  if (options.benchmark) std::cout << frameTimes.summary() << "\n";
  if (!options.record.empty()) writeRecording(options.record, recording);
  std::cout << "orientation: " << formatWxyz(viewer.view().orientation) << "\n";
  return kExitOk;
}

}  // namespace quatview
