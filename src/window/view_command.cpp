// `quatview view`: the window, its event loop, record and replay, screenshots and frame timing.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <vector>

#include <chrono>

#include "commands/commands.h"
#include "commands/selector.h"
#include "commands/window_module.h"
#include "core/error.h"
#include "core/keyframe_file.h"
#include "core/rotation.h"
#include "ibl/environment.h"
#include "image/image_sink.h"
#include "scene/gltf_loader.h"
#include "scene/pose.h"
#include "verify/pixel_orientation.h"
#include "viewer/file_watch.h"
#include "viewer/model_folder.h"
#include "viewer/recording.h"
#include "viewer/viewer.h"
#include "window/hud.h"
#include "window/window_host.h"

namespace quatview {
namespace {

using Clock = std::chrono::steady_clock;

// The window while the pointer moves the view (a drag, a pan, a scroll zoom): each frame is a draft,
// FrameQuality::Draft at 1/kDraftDivisor of the window's width and height, scaled up onto it (bilinear),
// without the HUD's pixel self-check. The full frame (`render`'s pixels) follows once no input has come
// for kSettleDelay after a draft (and at once on any input that does not move the view: a release, a
// key, a screenshot): with a draft's and the full frame's own time, within 100 ms of the pointer
// stopping on a machine that draws the full frame in 40 ms. A draft of a big scene also draws coarser
// triangle lists (render/draft_mesh.h: at most kDraftTriangleBudget triangles).
constexpr int kDraftDivisor = 2;
constexpr auto kSettleDelay = std::chrono::milliseconds(50);

std::string modelName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// The first free quatview_screenshot_NNNN.png in the working folder.
std::string nextScreenshotPath() {
  for (int i = 1;; ++i) {
    char name[64];
    std::snprintf(name, sizeof name, "quatview_screenshot_%04d.png", i);
    if (!std::filesystem::exists(name)) return name;
  }
}

// Frame times of the frames drawn, in milliseconds, and how many of them were drafts.
class FrameTimes {
 public:
  void add(double ms, bool draft, std::size_t triangles) {
    all_.push_back(ms);
    if (draft) {
      drafts_.push_back(ms);
      draftTriangles_ = triangles;
    } else {
      fullTriangles_ = triangles;
    }
  }
  double recentMean() const {  // over the last 60 frames, for the HUD
    const std::size_t n = std::min<std::size_t>(all_.size(), 60);
    return n ? std::accumulate(all_.end() - static_cast<std::ptrdiff_t>(n), all_.end(), 0.0) / static_cast<double>(n)
             : 0;
  }
  std::string summary() const {
    if (all_.empty()) return "frames: 0";
    std::vector<double> sorted = all_;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t p99 =
        std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size())));
    char text[160];
    std::snprintf(text, sizeof text, "frames: %zu, mean frame time: %.3f ms, 99th percentile: %.3f ms, max: %.3f ms",
                  sorted.size(), mean(sorted), sorted[p99], sorted.back());
    return text;
  }
  // "draft frames: 240 (1/2 size, 1 sample, 11445 of 100000 triangles), mean 9.860 ms": the drafts
  // among all frames, and the triangles the last draft and the last full frame drew.
  std::string draftSummary() const {
    char text[200];
    std::snprintf(text, sizeof text, "draft frames: %zu (1/%d size, 1 sample, %zu of %zu triangles), mean %.3f ms",
                  drafts_.size(), kDraftDivisor, draftTriangles_, fullTriangles_, mean(drafts_));
    return text;
  }

 private:
  static double mean(const std::vector<double>& ms) {
    return ms.empty() ? 0 : std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
  }
  std::vector<double> all_, drafts_;
  std::size_t draftTriangles_ = 0, fullTriangles_ = 0;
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
    const PixelCamera camera = framingPixelCamera(scene.framing, kSize, kSize, view.projection);
    const glm::quat recovered(orientationFromPixels(frame.coordinates, frame.depth, camera).rotation);
    info.recovered = recovered;
    info.recoveredErrorDegrees = glm::degrees(static_cast<double>(angleBetween(recovered, view.orientation)));
  } catch (const std::invalid_argument&) {  // nothing on screen to measure (an empty scene)
    info.recovered.reset();
  }
  info.measuredFor = view.orientation;
}

// What the renderer was last given of the file's animation: the framing of the animation playing
// (fixed while it plays, so neither its motion nor a rotation moves the camera) and the pose at the
// viewer's time, each recomputed only when it changed.
class PoseSync {
 public:
  void reset() { *this = PoseSync{}; }  // a new scene: the renderer is back at its rest pose and framing
  void apply(Renderer& renderer, const Scene& scene, const FileAnimation& animation) {
    if (animation.index != framed_) {
      renderer.setFraming(animation.index >= 0 ? framingOf(scene, animation.index) : scene.framing);
      framed_ = animation.index;
    }
    if (animation.index != posed_ || animation.time != time_) {
      poseAt(scene, animation.index, animation.time, pose_);
      renderer.setPose(pose_);
      posed_ = animation.index;
      time_ = animation.time;
    }
  }

 private:
  // Sampling a whole animation takes a while on a large model: each animation's framing once.
  const Framing& framingOf(const Scene& scene, int animation) {
    framings_.resize(scene.animations.size());
    std::optional<Framing>& framing = framings_[static_cast<std::size_t>(animation)];
    if (!framing) framing = animationFraming(scene, animation);
    return *framing;
  }

  std::vector<std::optional<Framing>> framings_;
  int framed_ = -1, posed_ = -1;  // the renderer starts at the rest framing and pose (setScene)
  double time_ = 0;
  Pose pose_;
};

// The animation a model opens with: --animation (resolved against this model), else the first.
int startAnimation(const std::string& path, const Scene& scene, const std::string& selector) {
  if (!selector.empty()) return resolveSelector(path, "--animation", selector, namesOf(scene.animations), "animation");
  return scene.animations.empty() ? -1 : 0;
}

// What the window shows, which tells an event source whether (and how long) to wait for input.
enum class Shown {
  Current,  // the picture is up to date: wait for input
  Stale,    // a frame is due (a change, a refresh, an animation): gather input without waiting
  Draft,    // a draft (the pointer was moving the view): the full frame is due once the pointer stops
};

// Where the loop's events come from: the window (live input) or a recording (a replay). The loop is
// the same for both; only a source knows whether to wait, when the pointer stopped, and when a replay
// is over.
class EventSource {
 public:
  virtual ~EventSource() = default;
  // The events to handle before the next frame; none after a draft means the pointer stopped.
  virtual std::vector<InputEvent> next(Shown shown) = 0;
  // Live input: the HUD may take the mouse and keyboard, and any event redraws (the HUD reacts to hover).
  virtual bool live() const = 0;
  // A replay whose last event has been handed out.
  virtual bool ended() const { return false; }
};

class LiveInput : public EventSource {
 public:
  // `watching`: idle waits end after FileWatch::kWatchInterval, for --watch to look at the file.
  LiveInput(WindowHost& window, const ViewerController& viewer, bool watching)
      : window_(window), viewer_(viewer), watching_(watching) {}
  std::vector<InputEvent> next(Shown shown) override {
    if ((window_.iconified() || shown == Shown::Current) && watching_)
      window_.waitEvents(std::chrono::duration<double>(FileWatch::kWatchInterval).count());
    else if (window_.iconified() || shown == Shown::Current)
      window_.waitEvents();  // idle, or minimised (nothing can be drawn): no CPU until something happens
    else if (shown == Shown::Draft)
      window_.waitEvents(std::chrono::duration<double>(kSettleDelay).count());  // no event: the pointer stopped
    else
      window_.pollEvents();
    std::vector<InputEvent> events = window_.takeEvents();
    const auto now = Clock::now();
    if (viewer_.animating() && lastFrameStart_) {
      // The animation's clock, as an event so that recordings replay it exactly. A stall (a dragged
      // window, a breakpoint) does not jump the animation by more than 0.1 s. None before the first
      // frame: it shows the animation's start (so `view --screenshot` is deterministic).
      InputEvent tick;
      tick.type = InputType::Tick;
      tick.seconds = std::min(std::chrono::duration<double>(now - *lastFrameStart_).count(), 0.1);
      events.push_back(tick);
    }
    lastFrameStart_ = now;
    return events;
  }
  bool live() const override { return true; }

 private:
  WindowHost& window_;
  const ViewerController& viewer_;
  bool watching_;
  std::optional<Clock::time_point> lastFrameStart_;
};

// Recorded input replaces live input: each call hands out the events of the next recorded frame that
// has any (frames in which nothing happened would draw the same picture again, so they are skipped: a
// replay takes time in proportion to its events, whatever its frame numbers). After a draft, a frame
// without events is not skipped: there the session drew the full frame, and so does the replay.
class ReplayInput : public EventSource {
 public:
  ReplayInput(WindowHost& window, const InputRecording& recording) : window_(window), recording_(recording) {}
  std::vector<InputEvent> next(Shown shown) override {
    window_.pollEvents();
    window_.takeEvents();  // live input is ignored while the replay runs (closing the window still works)
    std::vector<InputEvent> events;
    const std::vector<InputEvent>& all = recording_.events;
    if (shown == Shown::Draft && (ended() || all[next_].frame > lastFrame_ + 1)) return events;
    if (next_ < all.size()) {
      lastFrame_ = all[next_].frame;
      while (next_ < all.size() && all[next_].frame == lastFrame_) {
        const InputEvent& e = all[next_++];
        if (e.type == InputType::Resize) window_.setWindowSize(e.width, e.height);
        events.push_back(e);
      }
    }
    return events;
  }
  bool live() const override { return false; }
  bool ended() const override { return next_ == recording_.events.size(); }

 private:
  WindowHost& window_;
  const InputRecording& recording_;
  std::size_t next_ = 0;
  std::uint64_t lastFrame_ = 0;  // of the events handed out last
};

// Runs `write` (an output the user asked for from the window); a failure is shown, never ends the viewer.
template <typename Write>
void writeFromWindow(Write write, std::string& shownError) {
  try {
    write();
  } catch (const std::exception& e) {  // InputError (no such folder), SystemError (a full disk)
    shownError = e.what();
    std::cerr << messageLine("quatview: error: ", shownError) << "\n";
  }
}

// One `view` session: the model, the window, the renderer and the viewer, and what the loop does with
// them each frame.
class ViewSession {
 public:
  ViewSession(const ViewOptions& options, LoadedScene loaded, std::string modelPath,
              const std::shared_ptr<const PrefilteredEnvironment>& environment, int width, int height)
      : options_(options),
        loaded_(std::move(loaded)),
        modelPath_(std::move(modelPath)),
        window_(width, height, "quatview - " + modelName(modelPath_), /*vsync=*/!options.benchmark),
        renderer_(window_.loader()),
        hud_(window_.handle()),
        viewer_(options.view, window_.windowSize().x, window_.windowSize().y),
        recording_{window_.windowSize().x, window_.windowSize().y, {}},
        browsed_(modelPath_) {
    if (options.watch) watch_.emplace(modelPath_);
    renderer_.setEnvironment(environment);
    renderer_.setScene(loaded_.scene);
    info_.showStats = options.hud;
    info_.environmentLoaded = environment != nullptr;
  }

  WindowHost& window() { return window_; }
  ViewerController& viewer() { return viewer_; }
  const Scene& scene() const { return loaded_.scene; }
  std::uint64_t frames() const { return frame_; }
  const InputRecording& recording() const { return recording_; }
  const FrameTimes& frameTimes() const { return frameTimes_; }
  Renderer& renderer() { return renderer_; }

  // Hands the events to the viewer (after what the HUD did last frame, when live) and records them;
  // true when one of them moved the view by the pointer. `shown` becomes Stale when one changed it.
  bool handle(std::vector<InputEvent> events, bool live, Shown& shown) {
    // A replay has the HUD's events in its recording: live ones (the pointer over a replay) are dropped.
    if (live) events.insert(events.begin(), hudEvents_.begin(), hudEvents_.end());
    hudEvents_.clear();
    bool moved = false;
    for (InputEvent& e : events) {
      e.frame = frame_;
      if (!options_.record.empty()) recording_.events.push_back(e);
      const bool hudInput = live && e.type != InputType::Control && e.type != InputType::Tick;
      if (viewer_.handle(e, hudInput && hud_.wantsMouse(), hudInput && hud_.wantsKeyboard()) || live)
        shown = Shown::Stale;
      moved = moved || viewer_.movedByPointer();
    }
    return moved;
  }

  // What the viewer asked for beyond the picture: dropped files, another scene, saving the keyframes
  // (each sets `shown` to Stale). False when it asked to quit.
  bool serveRequests(Shown& shown) {
    for (const std::string& path : viewer_.takeDroppedPaths()) {
      LoadOptions load = options_.load;
      load.scene.clear();  // --scene names a scene of the model given, not of a dropped file
      reload(path, load, 0);
      shown = Shown::Stale;
    }
    if (const std::optional<int> scene = viewer_.takeSceneRequest()) {
      LoadOptions load = options_.load;
      load.scene = std::to_string(*scene);
      reload(modelPath_, load, viewer_.animation().index);
      shown = Shown::Stale;
    }
    if (const std::optional<int> step = viewer_.takeFolderStep()) {
      if (const std::optional<std::string> next = neighbourModel(browsed_, *step)) {
        LoadOptions load = options_.load;
        load.scene.clear();  // as for a dropped file
        browsed_ = *next;    // a model that fails is stepped over by the next press, not tried again
        reload(*next, load, 0);
      } else {
        shownError_ = "no other .gltf or .glb file in the folder of " + modelPath_;
      }
      shown = Shown::Stale;
    }
    if (watch_ && watch_->changed()) {  // the file changed on disk: the same model again, as it is now
      reload(modelPath_, options_.load, viewer_.animation().index);
      shown = Shown::Stale;
    }
    if (viewer_.takeSaveKeyframesRequest()) {
      saveKeyframes();
      shown = Shown::Stale;
    }
    return !viewer_.takeQuitRequest();
  }

  // Draws, presents and times one frame; what is then shown.
  Shown draw(FrameQuality quality) {
    const auto start = Clock::now();
    const glm::ivec2 framebuffer = window_.framebufferSize();
    const bool draft = quality == FrameQuality::Draft;
    poseSync_.apply(renderer_, loaded_.scene, viewer_.animation());
    if (draft)
      renderer_.render(viewer_.view(), std::max(1, framebuffer.x / kDraftDivisor),
                       std::max(1, framebuffer.y / kDraftDivisor), quality);
    else
      renderer_.render(viewer_.view(), framebuffer.x, framebuffer.y);
    const std::size_t triangles = renderer_.stats().trianglesDrawn;  // before the self-check draws
    renderer_.present(framebuffer.x, framebuffer.y);
    info_.modelName = modelName(modelPath_);
    info_.triangles = loaded_.scene.drawnTriangleCount();
    info_.frameMilliseconds = frameTimes_.recentMean();
    info_.constraintAxis = viewer_.constraintAxis();
    info_.error = shownError_;
    // Horn's check assumes the model is rigid, as at the rest pose; a posed model is not measured.
    info_.selfCheckPaused = viewer_.animation().index >= 0;
    if (options_.hud && !options_.benchmark && !info_.selfCheckPaused && !draft)
      measureOrientation(renderer_, loaded_.scene, viewer_.view(), info_);
    info_.showHelp = viewer_.helpVisible();
    info_.track = &viewer_.track();
    info_.playTime = viewer_.playTime();
    info_.playing = viewer_.playing();
    info_.scene = &loaded_.scene;
    info_.animation = &viewer_.animation();
    info_.view = &viewer_.view();
    info_.scale = options_.hudScale > 0 ? options_.hudScale : window_.contentScale();
    HudActions actions = hud_.draw(info_, viewer_.view().orientation);
    if (options_.hudLayout) printLayoutIfChanged();
    hudEvents_ = std::move(actions.events);
    window_.swapBuffers();
    frameTimes_.add(std::chrono::duration<double, std::milli>(Clock::now() - start).count(), draft, triangles);
    ++frame_;
    if (!hudEvents_.empty() || actions.settle) return Shown::Stale;
    return draft ? Shown::Draft : Shown::Current;
  }

  void writeScreenshot() {  // S: the last frame, always a full one
    writeFromWindow(
        [&] {
          const std::string path = nextScreenshotPath();
          writeImage(path, renderer_.readPixels());
          std::cout << "screenshot: " << path << std::endl;
        },
        shownError_);
  }

 private:
  void printLayoutIfChanged() {
    std::string layout = hud_.layout().describe();
    if (layout == printedLayout_) return;
    std::cout << "hud-layout: " << layout << std::endl;
    printedLayout_ = std::move(layout);
  }

  // Opens `path` in place of the current model (a dropped file, another scene); a failure is shown and
  // the current model stays (a FIFO or device is refused unopened).
  void reload(const std::string& path, const LoadOptions& load, int startWith) {
    try {
      LoadedScene next = loadModelWithWarnings(path, load);
      loaded_ = std::move(next);
      renderer_.setScene(loaded_.scene);
      poseSync_.reset();
      modelPath_ = path;
      // The framing camera: a file camera's node may not be in the scene now shown.
      viewer_.openModel(loaded_.scene, startWith < static_cast<int>(loaded_.scene.animations.size()) ? startWith : -1);
      viewer_.resetFraming();
      info_.recovered.reset();  // measure the new model
      window_.setTitle("quatview - " + modelName(modelPath_));
      browsed_ = path;                                                        // Page Down goes on from a dropped file
      if (watch_ && watch_->path() != modelPath_) watch_->watch(modelPath_);  // --watch follows the model shown
      shownError_.clear();
    } catch (const std::exception& e) {
      shownError_ = e.what();
      std::cerr << messageLine("quatview: error: ", shownError_) << "\n";
    }
  }

  // Ctrl+S writes the track back where it came from (a new file when --keyframes names none yet).
  void saveKeyframes() {
    if (viewer_.track().empty()) {
      std::cerr << "quatview: warning: no keyframes to save (K adds one)\n";
      return;
    }
    const std::string path = options_.keyframes.empty() ? "quatview_keyframes.json" : options_.keyframes;
    writeFromWindow(
        [&] {
          writeKeyframes(path, viewer_.track());  // atomic: a failure keeps the previous file
          std::cout << "keyframes: " << path << std::endl;
        },
        shownError_);
  }

  const ViewOptions& options_;
  LoadedScene loaded_;
  std::string modelPath_;
  WindowHost window_;
  Renderer renderer_;
  Hud hud_;
  ViewerController viewer_;
  PoseSync poseSync_;
  InputRecording recording_;
  std::uint64_t frame_ = 0;
  std::string shownError_;  // the last failed load or write, in the HUD until the next success
  FrameTimes frameTimes_;
  HudInfo info_;
  std::string printedLayout_;          // --hud-layout: the last layout printed
  std::optional<FileWatch> watch_;     // --watch: the model's file
  std::string browsed_;                // Page Down/Up: the model last tried (a failed one too)
  std::vector<InputEvent> hudEvents_;  // what the HUD did last frame: handled (and recorded) before new input
};

}  // namespace

int runView(const ViewOptions& options) {
  // Everything that can be wrong with the input is found before a window opens.
  std::optional<InputRecording> replay;
  if (!options.replay.empty()) replay = readRecording(options.replay);
  std::string modelPath = options.model.empty() ? defaultModelPath() : options.model;
  LoadedScene loaded = loadModelWithWarnings(modelPath, options.load);
  const int animation = startAnimation(modelPath, loaded.scene, options.motion.animation);
  const int camera = options.motion.camera.empty() ? -1
                                                   : resolveSelector(modelPath, "--camera", options.motion.camera,
                                                                     namesOf(loaded.scene.cameras), "camera");
  const std::shared_ptr<const PrefilteredEnvironment> environment = loadEnvironment(options.light.environment);
  std::optional<KeyframeTrack> startTrack;
  if (!options.keyframes.empty() && std::filesystem::exists(options.keyframes)) {
    std::vector<std::string> warnings;
    startTrack = readKeyframes(options.keyframes, warnings);  // a FIFO or a device is refused unopened
    for (const std::string& w : warnings) printWarning(options.keyframes, w);
  }

  ViewSession session(options, std::move(loaded), modelPath, environment, replay ? replay->width : options.width,
                      replay ? replay->height : options.height);
  WindowHost& window = session.window();
  ViewerController& viewer = session.viewer();
  viewer.openModel(session.scene(), animation, camera);
  if (startTrack) viewer.setTrack(std::move(*startTrack));
  std::unique_ptr<EventSource> source;
  if (replay)
    source = std::make_unique<ReplayInput>(window, *replay);
  else
    source = std::make_unique<LiveInput>(window, viewer, options.watch);

  Shown shown = Shown::Stale;  // the first frame is due
  while (!window.shouldClose()) {
    const std::vector<InputEvent> events = source->next(viewer.animating() ? Shown::Stale : shown);
    if (window.takeRefreshRequest() && shown == Shown::Current) shown = Shown::Stale;
    const bool moved = session.handle(events, source->live(), shown);
    if (!session.serveRequests(shown)) break;
    // A replay draws every frame it replays, minimised or not; a screenshot is always of a full frame.
    if (!source->live() || (shown != Shown::Current && !window.iconified()))
      shown = session.draw(moved && !viewer.screenshotRequested() ? FrameQuality::Draft : FrameQuality::Full);
    if (viewer.takeScreenshotRequest()) session.writeScreenshot();
    if (source->ended() && shown != Shown::Draft) {  // the replay's last frame is drawn, and full
      if (options.benchmark || !options.screenshot.empty()) break;
      source = std::make_unique<LiveInput>(window, viewer, options.watch);
    }
    if (!replay && !options.screenshot.empty() && session.frames() > 0) break;  // one frame, saved below
  }

  if (!options.screenshot.empty()) {
    writeImage(options.screenshot, session.renderer().readPixels());
    std::cout << "screenshot: " << options.screenshot << "\n";
  }
  if (options.benchmark)
    std::cout << session.frameTimes().summary() << "\n" << session.frameTimes().draftSummary() << "\n";
  if (!options.record.empty()) writeRecording(options.record, session.recording(), session.frames());
  std::cout << "orientation: " << formatWxyz(viewer.view().orientation) << "\n";
  const FileAnimation& played = viewer.animation();
  if (played.index >= 0) {
    // The time in full (17 digits: `quatview render --animation N --time T` poses the same).
    char line[96];
    std::snprintf(line, sizeof line, "animation: %d, time: %.17g s, %s", played.index, played.time,
                  played.playing ? "playing" : "paused");
    std::cout << line << "\n";
  }
  return kExitOk;
}

}  // namespace quatview

// The module's entry point (app/window_module.h): C linkage, so the executable finds it by name.
extern "C" __attribute__((visibility("default"))) int quatview_run_view(const quatview::ViewOptions* options) {
  return quatview::runView(*options);
}
