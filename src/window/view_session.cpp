#include "window/view_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands/commands.h"
#include "core/error.h"
#include "core/keyframe_file.h"
#include "core/rotation.h"
#include "image/image_sink.h"
#include "verify/pixel_orientation.h"
#include "viewer/model_folder.h"
#include "viewer/recent_files.h"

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

}  // namespace

ViewSession::ViewSession(const ViewOptions& options, LoadedScene loaded, std::string modelPath,
                         const std::shared_ptr<const PrefilteredEnvironment>& environment, int width, int height)
    : options_(options),
      loaded_(std::move(loaded)),
      modelPath_(std::move(modelPath)),
      window_(width, height, "quatview - " + modelName(modelPath_), /*vsync=*/!options.benchmark),
      renderer_(window_.loader()),
      hud_(window_.handle()),
      viewer_(options.view, window_.windowSize().x, window_.windowSize().y),
      recording_{window_.windowSize().x, window_.windowSize().y, {}},
      environmentLoaded_(environment != nullptr),
      browsed_(modelPath_) {
  if (options.watch) watch_.emplace(modelPath_);
  rememberOpened();
  renderer_.setEnvironment(environment);
  renderer_.setScene(loaded_.scene);
  outline_ = buildOutline(loaded_.scene);
  // --rotation orbit, and as the recording's first event, so that its replay drags as the session did.
  viewer_.openWithRotationMode(options.rotation);
  if (options.rotation != RotationMode::Arcball)
    hudEvents_.push_back(controlEvent(ViewerControl::RotationMode, static_cast<double>(options.rotation)));
}

bool ViewSession::handle(std::vector<InputEvent> events, bool live, Shown& shown) {
  // A replay has the HUD's events in its recording: live ones (the pointer over a replay) are dropped.
  if (live) events.insert(events.begin(), hudEvents_.begin(), hudEvents_.end());
  hudEvents_.clear();
  bool moved = false;
  for (std::size_t i = 0; i < events.size(); ++i) {
    InputEvent& e = events[i];
    e.frame = frame_;
    const bool hudInput = live && e.type != InputType::Control && e.type != InputType::Tick;
    // A key typed into the HUD (a field, the file browser) is the HUD's: what it made of the keys is
    // recorded instead (an Orientation control, a Drop), so a replay does not run them as commands.
    // Releases are kept, so that no held key stays down in the replay.
    const bool typedIntoHud =
        hudInput && e.type == InputType::Key && e.action != ButtonAction::Release && hud_.wantsKeyboard();
    if (!options_.record.empty() && !typedIntoHud) recording_.events.push_back(e);
    const Handled handled = viewer_.handle(e, hudInput && hud_.wantsMouse(), hudInput && hud_.wantsKeyboard());
    if (handled || live) shown = Shown::Stale;
    moved = moved || handled.movedByPointer;
    // A live click becomes a Pick event, handled (and recorded) next; a replay's clicks pick nothing.
    if (const std::optional<glm::dvec2> click = viewer_.takeClick(); click && live)
      events.insert(events.begin() + static_cast<std::ptrdiff_t>(i) + 1, pickEvent(click->x, click->y));
    if (const std::optional<glm::dvec2> at = viewer_.takePickRequest()) servePick(*at);
  }
  return moved;
}

bool ViewSession::serveRequests(Shown& shown) {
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
  if (viewer_.takeOpenFileRequest()) {  // Ctrl+O: the browser on the model's folder
    const std::filesystem::path folder = std::filesystem::path(modelPath_).parent_path();
    hud_.openFiles(folder.empty() ? "." : folder.string(), readRecentFiles(recentFilesPath()));
    shown = Shown::Stale;
  }
  if (viewer_.takeSaveKeyframesRequest()) {
    saveKeyframes();
    shown = Shown::Stale;
  }
  return !viewer_.takeQuitRequest();
}

Shown ViewSession::draw(FrameQuality quality) {
  const auto start = Clock::now();
  const glm::ivec2 framebuffer = window_.framebufferSize();
  const bool draft = quality == FrameQuality::Draft;
  poseSync_.apply(renderer_, loaded_.scene, viewer_.animation(), viewer_.framedNode());
  if (draft)
    renderer_.render(viewer_.view(), std::max(1, framebuffer.x / kDraftDivisor),
                     std::max(1, framebuffer.y / kDraftDivisor), quality);
  else
    renderer_.render(viewer_.view(), framebuffer.x, framebuffer.y);
  if (const std::optional<SurfacePick>& selected = viewer_.selection().selected())
    renderer_.outline(viewer_.view(), selected->node, selected->primitive);
  const std::size_t triangles = renderer_.stats().trianglesDrawn;  // before the self-check draws
  if (viewer_.helpVisible()) {
    // The help takes the window's right: the scene is shown whole, scaled, at its left.
    const glm::ivec2 size = window_.windowSize();
    const float pixels = static_cast<float>(framebuffer.x) / static_cast<float>(std::max(1, size.x));
    const float scale = options_.hudScale > 0 ? options_.hudScale : window_.contentScale(), margin = 10 * scale;
    const HudRect at =
        pictureBesideHelp(static_cast<float>(size.x), static_cast<float>(size.y),
                          helpPanelWidth(static_cast<float>(size.x), std::round(13 * scale), margin), margin);
    const auto px = [&](float v) { return static_cast<int>(std::lround(v * pixels)); };
    renderer_.presentInto(framebuffer.x, framebuffer.y, px(at.x), px(at.y), std::max(1, px(at.width)),
                          std::max(1, px(at.height)), viewer_.view().background);
  } else {
    renderer_.present(framebuffer.x, framebuffer.y);
  }
  // The first frame's HUD shows its own picture's time (no frame has ended yet to show).
  double drawingMs = 0;
  if (options_.hud && !frameTimes_.hasFullFrame()) {
    renderer_.finish();
    drawingMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }
  // Horn's check assumes the model is rigid, as at the rest pose; a posed model is not measured.
  selfCheck_.paused = viewer_.animation().index >= 0 || viewer_.framedNode() >= 0;  // a part framed: its own camera
  const auto checkStart = Clock::now();
  if (options_.hud && !options_.benchmark && !selfCheck_.paused && !draft) measureOrientation();
  const double selfCheckMs = std::chrono::duration<double, std::milli>(Clock::now() - checkStart).count();
  if (outline_.variant != viewer_.view().variant) outline_ = buildOutline(loaded_.scene, viewer_.view().variant);
  updateNotice();
  HudActions actions = hud_.draw(hudModel(drawingMs), window_.takeTyped());
  if (options_.hudLayout) printLayoutIfChanged();
  if (!draft && viewer_.takeScreenshotWithHudRequest()) writeWindowScreenshot();
  hudEvents_ = std::move(actions.events);
  window_.swapBuffers();
  frameTimes_.add(std::chrono::duration<double, std::milli>(Clock::now() - start).count(), draft, triangles,
                  selfCheckMs);
  ++frame_;
  if (!hudEvents_.empty() || actions.settle) return Shown::Stale;
  return draft ? Shown::Draft : Shown::Current;
}

HudModel ViewSession::hudModel(double drawingMs) const {
  HudModel model(loaded_.scene, viewer_.track());
  model.modelName = modelName(modelPath_);
  model.triangles = loaded_.scene.drawnTriangleCount();
  model.frameTimes = frameTimes_.hudLine(drawingMs);
  model.orientation = viewer_.view().orientation;
  model.constraintAxis = viewer_.constraintAxis();
  model.rotation = viewer_.rotationMode();
  model.error = shownError_;
  model.warnings = loaded_.warnings;
  if (shownModes_) model.modes = switchedModes(*shownModes_);
  model.notice = notice_;
  model.showStats = options_.hud;
  model.showHelp = viewer_.helpVisible();
  model.outline = viewer_.outlineVisible() ? &outline_ : nullptr;
  model.framedNode = viewer_.framedNode();
  model.selectedNode = viewer_.selection().selectedNode();  // a pick selects its node in the outline
  model.selfCheck = selfCheck_;
  model.keyframes = viewer_.keyframePlayhead();
  model.animation = viewer_.animation();
  model.view = viewer_.view();
  model.environmentLoaded = environmentLoaded_;
  model.scale = options_.hudScale > 0 ? options_.hudScale : window_.contentScale();
  model.selection = hudSelection();
  return model;
}

void ViewSession::servePick(glm::dvec2 at) {
  const glm::ivec2 framebuffer = window_.framebufferSize(), size = window_.windowSize();
  const auto pixel = [](double coordinate, int pixels, int units) {
    return std::clamp(static_cast<int>(std::floor(coordinate * pixels / std::max(units, 1))), 0, pixels - 1);
  };
  const int x = pixel(at.x, framebuffer.x, size.x), y = pixel(at.y, framebuffer.y, size.y);
  const Pick pick{x, y, renderer_.pick(viewer_.view(), framebuffer.x, framebuffer.y, x, y)};
  std::cout << pickJson(loaded_.scene, pick) << std::endl;
  if (const std::optional<Measurement> m = viewer_.selection().add(pick)) std::cout << measurementJson(*m) << std::endl;
}

HudSelection ViewSession::hudSelection() const {
  const Selection& selection = viewer_.selection();
  HudSelection shown;
  shown.picked = selection.selected();
  if (shown.picked) {
    shown.nodeName = loaded_.scene.nodes[static_cast<std::size_t>(shown.picked->node)].name;
    if (shown.picked->material >= 0)
      shown.materialName = loaded_.scene.materials[static_cast<std::size_t>(shown.picked->material)].name;
  }
  shown.measuring = selection.measuring();
  shown.measurement = selection.measurement();
  const glm::ivec2 framebuffer = window_.framebufferSize(), size = window_.windowSize();
  for (const glm::vec3& point : selection.points())
    if (const std::optional<glm::vec2> seen = renderer_.project(viewer_.view(), framebuffer.x, framebuffer.y, point))
      shown.points.push_back(*seen * glm::vec2(size) / glm::vec2(glm::max(framebuffer, glm::ivec2(1))));
  return shown;
}

// A small coordinates pass, and Horn's method on its pixels, whenever the orientation changed since the
// last one.
void ViewSession::measureOrientation() {
  constexpr int kSize = 128;
  const ViewSettings& view = viewer_.view();
  if (selfCheck_.recovered && measuredFor_ == view.orientation) return;
  ViewSettings fitted = view;  // the pixels are read with the fitted camera
  fitted.zoom = 1.0f;
  fitted.pan = glm::vec2(0.0f);
  const MeasuredFrame frame = renderer_.renderMeasured(fitted, kSize, kSize);
  try {
    const PixelCamera camera = framingPixelCamera(loaded_.scene.framing, kSize, kSize, view.projection);
    const glm::quat recovered(orientationFromPixels(frame.coordinates, frame.depth, camera).rotation);
    selfCheck_.recovered = recovered;
    selfCheck_.errorDegrees = glm::degrees(static_cast<double>(angleBetween(recovered, view.orientation)));
  } catch (const std::invalid_argument&) {  // nothing on screen to measure (an empty scene)
    selfCheck_.recovered.reset();
  }
  measuredFor_ = view.orientation;
}

void ViewSession::writeScreenshot() {
  writeFromWindow(
      [&] {
        const std::string path = nextScreenshotPath();
        writeImage(path, renderer_.readPixels());
        std::cout << "screenshot: " << path << std::endl;
      },
      shownError_);
}

void ViewSession::printLayoutIfChanged() {
  std::string layout = hud_.layout().describe();
  if (hud_.layout().said != printedText_) {
    printedText_ = hud_.layout().said;
    std::cout << "hud-text: " << printedText_ << std::endl;
  }
  if (layout == printedLayout_) return;
  std::cout << "hud-layout: " << layout << std::endl;
  printedLayout_ = std::move(layout);
}

void ViewSession::updateNotice() {
  std::vector<ModeState> modes = modeStates(viewer_.view(), viewer_.rotationMode(), environmentLoaded_);
  const auto now = Clock::now();
  if (shownModes_)
    if (std::optional<std::string> notice = modeNotice(*shownModes_, modes)) {
      notice_ = std::move(*notice);
      noticeEnds_ = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kNoticeSeconds));
    }
  if (!notice_.empty() && now >= noticeEnds_) notice_.clear();
  shownModes_ = std::move(modes);
}

std::optional<std::chrono::steady_clock::time_point> ViewSession::redrawAt() const {
  if (notice_.empty()) return std::nullopt;
  return noticeEnds_;
}

void ViewSession::writeWindowScreenshot() {
  writeFromWindow(
      [&] {
        const std::string path = nextScreenshotPath();
        const glm::ivec2 framebuffer = window_.framebufferSize();
        writeImage(path, renderer_.readWindow(framebuffer.x, framebuffer.y));
        std::cout << "screenshot: " << path << std::endl;
      },
      shownError_);
}

void ViewSession::reload(const std::string& path, const LoadOptions& load, int startWith) {
  try {
    LoadedScene next = loadModelWithWarnings(path, load);
    loaded_ = std::move(next);
    renderer_.setScene(loaded_.scene);
    poseSync_.reset();
    viewer_.selection().clear();  // its node indices are the previous model's
    outline_ = buildOutline(loaded_.scene);
    modelPath_ = path;
    // The framing camera: a file camera's node may not be in the scene now shown.
    viewer_.openModel(loaded_.scene, startWith < static_cast<int>(loaded_.scene.animations.size()) ? startWith : -1);
    viewer_.resetFraming();
    selfCheck_.recovered.reset();  // measure the new model
    window_.setTitle("quatview - " + modelName(modelPath_));
    browsed_ = path;                                                        // Page Down goes on from a dropped file
    if (watch_ && watch_->path() != modelPath_) watch_->watch(modelPath_);  // --watch follows the model shown
    shownError_.clear();
    rememberOpened();
  } catch (const std::exception& e) {
    shownError_ = e.what();
    std::cerr << messageLine("quatview: error: ", shownError_) << "\n";
  }
}

void ViewSession::rememberOpened() {
  // A person's session only: a replay, a benchmark or a one-frame screenshot leaves the list alone.
  if (!options_.replay.empty() || options_.benchmark || !options_.screenshot.empty()) return;
  const std::filesystem::path file = recentFilesPath();
  if (file.empty()) return;
  try {
    writeRecentFiles(file, withRecentFile(readRecentFiles(file), modelPath_));
  } catch (const std::exception& e) {  // a read-only home, a folder in the way: the viewer goes on
    std::cerr << messageLine("quatview: warning: ", e.what()) << "\n";
  }
}

void ViewSession::saveKeyframes() {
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

}  // namespace quatview
