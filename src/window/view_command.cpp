// `quatview view`: the window's event loop, record and replay, and what it prints at exit. The session
// (window/view_session.h) draws each frame; an event source (window/event_source.h) feeds it.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "cli/messages.h"
#include "commands/commands.h"
#include "commands/node_choices.h"
#include "commands/resources.h"
#include "commands/selector.h"
#include "commands/window_module.h"
#include "core/error.h"
#include "core/keyframe_file.h"
#include "core/rotation.h"
#include "ibl/environment.h"
#include "image/image_sink.h"
#include "viewer/recording.h"
#include "viewer/viewer.h"
#include "window/event_source.h"
#include "window/heap_policy.h"
#include "window/view_session.h"

namespace quatview {
namespace {

// The animation a model opens with: --animation (resolved against this model), else the first.
int startAnimation(const std::string& path, const Scene& scene, const std::string& selector) {
  if (!selector.empty()) return resolveSelector(path, "--animation", selector, namesOf(scene.animations), "animation");
  return scene.animations.empty() ? -1 : 0;
}

}  // namespace

int runView(const ViewOptions& options) {
  mapLargeBlocks();  // resizes give their framebuffers back; an idle window its free pages (window/heap_policy.h)
  // Everything that can be wrong with the input is found before a window opens.
  std::optional<InputRecording> replay;
  if (!options.replay.empty()) replay = readRecording(options.replay);
  std::string modelPath = options.model;  // the parser resolved the default model
  LoadedScene loaded = loadModelWithWarnings(modelPath, options.load);
  const int animation = startAnimation(modelPath, loaded.scene, options.motion.animation);
  const int camera = options.motion.camera.empty() ? -1
                                                   : resolveSelector(modelPath, "--camera", options.motion.camera,
                                                                     namesOf(loaded.scene.cameras), "camera");
  const int variant = options.motion.variant.empty()
                          ? -1
                          : resolveSelector(modelPath, "--variant", options.motion.variant,
                                            namesOf(loaded.scene.variants), "material variant");
  ViewSettings parts;  // the outline's state on open
  const int framedNode = applyNodeChoices(modelPath, options.nodes, loaded.scene, parts);
  if (framedNode >= 0)  // a part with nothing to frame is refused before the window opens, as render refuses it
    framedNodeFraming(modelPath, loaded.scene, poseAt(loaded.scene, animation, 0.0), framedNode);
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
  viewer.openModel(session.scene(), animation, camera, variant);
  viewer.setNodeChoices(parts.hiddenNodes, parts.isolatedNode, framedNode);
  if (startTrack) viewer.setTrack(std::move(*startTrack));
  std::unique_ptr<EventSource> source;
  if (replay)
    source = std::make_unique<ReplayInput>(window, *replay);
  else
    source = std::make_unique<LiveInput>(window, viewer, options.watch);

  Shown shown = Shown::Stale;  // the first frame is due
  IdleTrim trim;
  while (!window.shouldClose()) {
    source->wakeAt(session.redrawAt());
    const Shown waitingOn = viewer.animating() ? Shown::Stale : shown;
    if (source->live() && waitingOn == Shown::Current) {  // about to wait for input: give back what is not shown
      session.renderer().releaseDraftTargets();
      trim.idle(std::chrono::steady_clock::now());
    }
    const std::vector<InputEvent> events = source->next(waitingOn);
    if (const auto at = session.redrawAt(); at && shown == Shown::Current && std::chrono::steady_clock::now() >= *at)
      shown = Shown::Stale;  // a notice's time is over: the frame without it
    if (window.takeRefreshRequest() && shown == Shown::Current) shown = Shown::Stale;
    const bool moved = session.handle(events, source->live(), shown);
    if (!session.serveRequests(shown)) break;
    // A replay draws every frame it replays, minimised or not; a screenshot is always of a full frame.
    if (!source->live() || (shown != Shown::Current && !window.iconified())) {
      shown = session.draw(moved && !viewer.screenshotRequested() && !viewer.screenshotWithHudRequested()
                               ? FrameQuality::Draft
                               : FrameQuality::Full);
      trim.drawn();
    }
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
    std::cout << session.frameTimes().summary() << "\n" << session.frameTimes().draftSummary(kDraftDivisor) << "\n";
  if (!options.record.empty()) writeRecording(options.record, session.recording(), session.frames());
  std::cout << "orientation: " << formatWxyz(viewer.view().orientation) << "\n";
  const FileAnimation& played = viewer.animation();
  if (played.index >= 0) {
    // The time in full (17 digits: `quatview render --animation N --time T` poses the same).
    char line[96];
    std::snprintf(line, sizeof line, "animation: %d, time: %.17g s, %s", played.index, played.playhead.time,
                  played.playhead.playing ? "playing" : "paused");
    std::cout << line << "\n";
  }
  return kExitOk;
}

}  // namespace quatview

// The module's entry point and interface version (commands/window_module.h): C linkage, so the
// executable finds them by name.
extern "C" __attribute__((visibility("default"))) int quatview_run_view(const quatview::ViewOptions* options) {
  return quatview::runView(*options);
}
extern "C" __attribute__((visibility("default"))) const int quatview_window_interface =
    quatview::kWindowModuleInterface;
