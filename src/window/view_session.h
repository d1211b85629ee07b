#pragma once
// One `view` session: the model, the window, the renderer, the HUD and the viewer, and what the loop
// does with them each frame (window/view_command.cpp runs the loop).
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/options.h"
#include "gltf/gltf_loader.h"
#include "ibl/environment.h"
#include "render/renderer.h"
#include "viewer/file_watch.h"
#include "viewer/hud_status.h"
#include "viewer/input_event.h"
#include "viewer/scene_outline.h"
#include "viewer/viewer.h"
#include "window/event_source.h"
#include "window/frame_times.h"
#include "window/hud.h"
#include "window/pose_sync.h"
#include "window/window_host.h"

namespace quatview {

// The window while the pointer moves the view (a drag, a pan, a scroll zoom): each frame is a draft,
// FrameQuality::Draft at 1/kDraftDivisor of the window's width and height, scaled up onto it (bilinear),
// without the HUD's pixel self-check. The full frame (`render`'s pixels) follows once no input has come
// for kSettleDelay after a draft (and at once on any input that does not move the view: a release, a
// key, a screenshot): with a draft's and the full frame's own time, within 100 ms of the pointer
// stopping on a machine that draws the full frame in 40 ms. A draft of a big scene also draws coarser
// triangle lists (render/draft_mesh.h: at most kDraftTriangleBudget triangles).
inline constexpr int kDraftDivisor = 2;

class ViewSession {
 public:
  ViewSession(const ViewOptions& options, LoadedScene loaded, std::string modelPath,
              const std::shared_ptr<const PrefilteredEnvironment>& environment, int width, int height);

  WindowHost& window() { return window_; }
  ViewerController& viewer() { return viewer_; }
  const Scene& scene() const { return loaded_.scene; }
  std::uint64_t frames() const { return frame_; }
  const InputRecording& recording() const { return recording_; }
  const FrameTimes& frameTimes() const { return frameTimes_; }
  Renderer& renderer() { return renderer_; }

  // Hands the events to the viewer (after what the HUD did last frame, when live) and records them;
  // true when one of them moved the view by the pointer. `shown` becomes Stale when one changed it.
  bool handle(std::vector<InputEvent> events, bool live, Shown& shown);
  // What the viewer asked for beyond the picture: dropped files, another scene, saving the keyframes
  // (each sets `shown` to Stale). False when it asked to quit.
  bool serveRequests(Shown& shown);
  // Draws, presents and times one frame; what is then shown.
  Shown draw(FrameQuality quality);
  void writeScreenshot();  // S: the last frame, always a full one
  // When the window must be drawn again though nothing happens (a notice's end), if ever.
  std::optional<std::chrono::steady_clock::time_point> redrawAt() const;

 private:
  HudModel hudModel(double drawingMs) const;  // what the HUD shows of this frame (drawn so far in drawingMs)
  void updateNotice();                        // a mode switched since the last frame: its notice
  void writeWindowScreenshot();               // Shift+S: the window as shown, before the swap
  void measureOrientation();                  // the HUD's self-check, when the orientation changed since the last
  void printLayoutIfChanged();
  // A click's pick (viewer.h takePickRequest) at window coordinates `at`: through the frame last drawn,
  // printed as JSON lines (viewer/selection.h) and handed to the selection.
  void servePick(glm::dvec2 at);
  HudSelection hudSelection() const;
  // Opens `path` in place of the current model (a dropped file, another scene); a failure is shown and
  // the current model stays (a FIFO or device is refused unopened).
  void reload(const std::string& path, const LoadOptions& load, int startWith);
  // Adds the model shown to the recent files (viewer/recent_files.h) in a live session.
  void rememberOpened();
  // Ctrl+S writes the track back where it came from (a new file when --keyframes names none yet).
  void saveKeyframes();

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
  std::string shownError_;                     // the last failed load or write, in the HUD until the next success
  FrameTimes frameTimes_{options_.benchmark};  // each frame's time only for --benchmark
  bool environmentLoaded_;
  SelfCheck selfCheck_;
  glm::quat measuredFor_{1, 0, 0, 0};  // the orientation selfCheck_.recovered was measured at
  std::string printedLayout_;          // --hud-layout: the last layout printed
  std::string printedText_;            // and the last hud-text
  std::optional<FileWatch> watch_;     // --watch: the model's file
  std::string browsed_;                // Page Down/Up: the model last tried (a failed one too)
  SceneOutline outline_;               // of the model shown, its materials as the variant drawn
  std::vector<InputEvent> hudEvents_;  // what the HUD did last frame: handled (and recorded) before new input
  std::optional<std::vector<ModeState>> shownModes_;  // the modes of the last frame drawn
  std::string notice_;                                // a mode switched, shown until noticeEnds_
  std::chrono::steady_clock::time_point noticeEnds_;
};

}  // namespace quatview
