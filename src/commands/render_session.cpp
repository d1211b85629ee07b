#include "commands/render_session.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "cli/checks.h"
#include "commands/commands.h"
#include "commands/node_choices.h"
#include "commands/selector.h"
#include "commands/sequence.h"
#include "core/error.h"
#include "core/files.h"
#include "core/keyframe_file.h"
#include "core/rotation.h"
#include "image/float_image.h"
#include "image/image_sink.h"
#include "image/webp_animation.h"
#include "render/view_camera.h"
#include "scene/animation.h"
#include "scene/pose.h"
#include "viewer/selection.h"

namespace quatview {
namespace {

// The float pass's RGBA values in 8 bits.
Image coordinatesImage8(const FloatImage& coordinates) {
  Image image(coordinates.width, coordinates.height);
  for (std::size_t i = 0; i < coordinates.data.size(); ++i)
    image.rgba[i] = static_cast<std::uint8_t>(std::lround(std::clamp(coordinates.data[i], 0.0f, 1.0f) * 255.0f));
  return image;
}

// The float pass (coordinates, or normals) by its path and --bits: a PFM holds RGB floats, NaN where
// empty; a PNG (or "-") the RGBA values, in 16 or 8 bits.
void writeCoordinates(const std::string& path, const FloatImage& coordinates, int bits) {
  if (imageFormat(path) == ImageFormat::Pfm) {
    FloatImage rgb(coordinates.width, coordinates.height, 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(coordinates.width) * coordinates.height; ++i)
      for (int c = 0; c < 3; ++c)
        rgb.data[i * 3 + c] =
            coordinates.data[i * 4 + 3] > 0 ? coordinates.data[i * 4 + c] : std::numeric_limits<float>::quiet_NaN();
    writeImage(path, rgb);
  } else if (bits == 16) {
    writeImage(path, coordinates);
  } else {
    writeImage(path, coordinatesImage8(coordinates));
  }
}

// "PATH W,X,Y,Z[ t=T]": what a sequence prints for each frame written.
std::string frameLine(const std::string& path, const glm::quat& orientation, const double* time) {
  std::ostringstream line;
  line << path << " " << formatWxyz(orientation);
  if (time) line << " t=" << *time;
  return line.str();
}

}  // namespace

std::unique_ptr<OffscreenHost> createRenderHost(Backend backend) {
  const StepTimer timer;
  std::unique_ptr<OffscreenHost> host = createOffscreenHost(backend);
  timer.done("OpenGL context: " + host->description());
  return host;
}

void requireSupportedSize(const OffscreenHost& host, const Renderer& renderer, int width, int height) {
  const RenderLimits& limits = renderer.limits();
  // A host reports 0 for a limit it does not know or set (EGL); the framebuffer limits always bind.
  const int maxWidth = host.maxWidth() > 0 ? std::min(host.maxWidth(), limits.maxWidth) : limits.maxWidth;
  const int maxHeight = host.maxHeight() > 0 ? std::min(host.maxHeight(), limits.maxHeight) : limits.maxHeight;
  if (width > maxWidth || height > maxHeight)
    throw InputError("", "--size",
                     std::to_string(width) + "x" + std::to_string(height) +
                         " is larger than this OpenGL implementation draws (at most " + std::to_string(maxWidth) + "x" +
                         std::to_string(maxHeight) + ")");
}

// KHR_materials_transmission's target is a lit frame's too where the scene has a transmissive material:
// counted once the model is known, before any GL object is made for it.
void requireTransmissionBudget(const RenderOptions& options, const Scene& scene) {
  if (options.view.shading != Shading::Lit) return;
  const auto transmissive = [](const Material& m) { return m.has(MaterialFeature::Transmission); };
  if (std::none_of(scene.materials.begin(), scene.materials.end(), transmissive)) return;
  const bool measuring = !options.depth.empty();
  const std::uint64_t bytes = frameBytes(options.width, options.height, true, measuring, kWantedSamples, true);
  if (bytes > options.maxFrameBytes)
    throw InputError("", "--size",
                     std::to_string(options.width) + "x" + std::to_string(options.height) + " needs " +
                         std::to_string(bytes) +
                         " bytes of frame memory with the transmission pass, more than the "
                         "limit of " +
                         std::to_string(options.maxFrameBytes) + " (--max-frame-bytes)");
}

// The context and what the renderer holds now: a job drawing the same scene and light as the last one
// uploads nothing again.
struct RenderSession::Gl {
  explicit Gl(Backend chosen) : backend(chosen) {}
  Backend backend;  // what --backend asked for: every job of the session draws with the one host
  std::unique_ptr<OffscreenHost> host = createRenderHost(backend);
  Renderer renderer{host->loader()};
  std::shared_ptr<const LoadedScene> scene;  // kept alive while the renderer draws it
  bool posed = false;                        // a pose or an animation's framing was set since setScene
  std::shared_ptr<const PrefilteredEnvironment> light;
  bool lightSet = false;
};

RenderSession::RenderSession(Jobs jobs) : jobs_(jobs) {}

RenderSession::~RenderSession() = default;

void RenderSession::prepare(const RenderOptions& options) {
  const std::string& modelPath = options.model;
  std::shared_ptr<const LoadedScene> loaded;
  std::shared_ptr<const PrefilteredEnvironment> light;
  if (!gl_) {
    // The first job loads the model and the environment on the second core while this one makes the
    // context and compiles the shaders (the two caches are separate, so the threads share nothing).
    auto loading = std::async(std::launch::async, [&]() -> std::shared_ptr<const LoadedScene> {
      if (jobs_ == Jobs::Many) return models_.load(modelPath, options.load);
      drawnOnce_ = std::make_shared<LoadedScene>(loadModelWithWarnings(modelPath, options.load));
      return drawnOnce_;
    });
    auto lighting = std::async(std::launch::async, [&] { return environments_.load(options.light.environment); });
    try {
      gl_ = std::make_unique<Gl>(options.backend);
    } catch (const SystemError&) {
      loading.get();  // a bad file is reported before a missing GL
      lighting.get();
      throw;
    }
    loaded = loading.get();
    light = lighting.get();
  } else {
    if (options.backend != gl_->backend)
      throw InputError("", "--backend", "a batch draws every job in one context: give --backend once, for all jobs");
    loaded = models_.load(modelPath, options.load);
    light = environments_.load(options.light.environment);
  }
  if (!gl_->lightSet || light != gl_->light) {
    gl_->renderer.setEnvironment(light);
    gl_->light = light;
    gl_->lightSet = true;
  }
  requireSupportedSize(*gl_->host, gl_->renderer, options.width, options.height);
  requireTransmissionBudget(options, loaded->scene);
  if (loaded != gl_->scene || gl_->posed) {
    gl_->renderer.setScene(loaded->scene);  // at its rest pose and framing
    gl_->scene = loaded;
    gl_->posed = false;
  }
}

RenderSession::Staged RenderSession::stage(const RenderOptions& options) {
  prepare(options);
  Renderer& renderer = gl_->renderer;
  const Scene& scene = gl_->scene->scene;
  const std::string& modelPath = options.model;
  Staged staged{options.view, -1, nullptr};
  ViewSettings& view = staged.view;
  if (!options.motion.camera.empty())
    view.camera = resolveSelector(modelPath, "--camera", options.motion.camera, namesOf(scene.cameras), "camera");
  if (!options.motion.variant.empty())
    view.variant =
        resolveSelector(modelPath, "--variant", options.motion.variant, namesOf(scene.variants), "material variant");
  staged.animation =
      options.motion.animation.empty()
          ? -1
          : resolveSelector(modelPath, "--animation", options.motion.animation, namesOf(scene.animations), "animation");
  staged.played = staged.animation >= 0 ? &scene.animations[static_cast<std::size_t>(staged.animation)] : nullptr;
  const int framedNode = applyNodeChoices(modelPath, options.nodes, scene, view);
  if (framedNode >= 0) {  // the part as drawn at the image's time (a sequence's start)
    const double time = staged.played && options.motion.timeGiven ? options.motion.time
                        : staged.played                           ? staged.played->start
                                                                  : 0.0;
    renderer.setFraming(framedNodeFraming(modelPath, scene, poseAt(scene, staged.animation, time), framedNode));
    gl_->posed = true;
  } else if (staged.played) {
    renderer.setFraming(animationFraming(scene, staged.animation));
    gl_->posed = true;
  }
  // The framing was the last reader of the vertex data: a lone render draws from the GL copy alone.
  if (drawnOnce_) releaseUploadedData(drawnOnce_->scene);
  if (staged.played && !options.sequence())
    renderer.setPose(
        poseAt(scene, staged.animation, options.motion.timeGiven ? options.motion.time : staged.played->start));
  return staged;
}

RenderSession::Planned RenderSession::plan(const RenderOptions& options) {
  // Bad input is reported before any GL work: the track first, the model while the context is made.
  std::optional<KeyframeTrack> track;
  if (!options.keyframes.empty()) {
    std::vector<std::string> warnings;
    track = readKeyframes(options.keyframes, warnings);
    for (const std::string& w : warnings) printWarning(options.keyframes, w);
  }
  Planned planned{stage(options), 0, {}, {}, {}};
  const Animation* played = planned.staged.played;
  planned.count = sequenceFrameCount(options, played ? played->duration() : 0.0);
  planned.orientations = sequenceOrientations(options, track ? &*track : nullptr, planned.count);
  if (played) planned.times = sequenceTimes(options, *played, planned.count);
  std::vector<double> stepTimes =
      planned.times;  // what the frame durations follow: the file's animation, else the track
  if (stepTimes.empty() && track && planned.count > 1)
    for (int k = 0; k < planned.count; ++k)
      stepTimes.push_back(track->startTime() + track->duration() * k / (planned.count - 1));
  planned.durationsMs = sequenceDurationsMs(stepTimes, planned.count);
  return planned;
}

Image RenderSession::drawFrame(const RenderOptions& options, const Planned& planned, ViewSettings& view,
                               std::size_t k) {
  Renderer& renderer = gl_->renderer;
  view.orientation = planned.orientations[k];
  if (planned.staged.played) renderer.setPose(poseAt(gl_->scene->scene, planned.staged.animation, planned.times[k]));
  renderer.render(view, options.width, options.height);
  return renderer.readPixels();
}

void RenderSession::renderJob(const RenderOptions& options, std::size_t tag) {
  if (!options.sequence()) {
    writeSingle(options, stage(options).view, tag);
    return;
  }
  const Planned planned = plan(options);
  ViewSettings view = planned.staged.view;
  const int count = planned.count;
  const auto time = [&](std::size_t k) { return planned.times.empty() ? nullptr : &planned.times[k]; };
  // Frame k+1 draws while frame k is encoded on the other core; the first failed frame stops the sequence.
  if (options.output == kStandardStream) {  // the parser let a sequence of one frame through (or one of --fps)
    if (count != 1) throw InputError("", "-o", oneImageOnStandardOutput(count));
    view.orientation = planned.orientations[0];
    if (planned.staged.played)
      gl_->renderer.setPose(poseAt(gl_->scene->scene, planned.staged.animation, planned.times[0]));
    printVerbose("frame 0: " + frameLine("-", planned.orientations[0], time(0)));
    writeSingle(options, view, tag);
    return;
  }
  if (imageFormat(options.output) == ImageFormat::Webp) {
    writeAnimation(options, planned);
    return;
  }
  const bool progress = showProgress();
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    Image pixels = drawFrame(options, planned, view, i);
    const std::string path = framePath(options.output, k);
    queue_.push(path, std::move(pixels), frameLine(path, planned.orientations[i], time(i)), tag);
    collectInto(false);
    const auto failed =
        std::find_if(failures_.begin(), failures_.end(), [tag](const Failure& f) { return f.tag == tag; });
    if (failed != failures_.end()) {
      queue_.cancel(tag);
      const std::exception_ptr error = failed->error;
      failures_.erase(failed);
      if (progress) std::cerr << "\n";
      std::rethrow_exception(error);
    }
    if (progress) std::cerr << "\rquatview: frame " << (k + 1) << "/" << count << std::flush;
  }
  if (progress) std::cerr << "\n";
}

RenderSession::Frames RenderSession::renderFrames(const RenderOptions& options, std::uint64_t maxBytes) {
  if (!options.sequence()) throw std::logic_error("renderFrames draws a sequence");
  const Planned planned = plan(options);
  const std::uint64_t bytes = static_cast<std::uint64_t>(planned.count) * static_cast<std::uint64_t>(options.width) *
                              static_cast<std::uint64_t>(options.height) * 4;
  if (bytes > maxBytes)
    throw InputError("", "--max-image-bytes",
                     std::to_string(planned.count) + " frames of " + std::to_string(options.width) + "x" +
                         std::to_string(options.height) + " take " + std::to_string(bytes) +
                         " bytes, more than the limit of " + std::to_string(maxBytes));
  Frames frames;
  frames.durationsMs = planned.durationsMs;
  ViewSettings view = planned.staged.view;
  for (std::size_t k = 0; k < planned.orientations.size(); ++k)
    frames.images.push_back(drawFrame(options, planned, view, k));
  return frames;
}

void RenderSession::writeAnimation(const RenderOptions& options, const Planned& planned) {
  collectInto(true);  // the lines of the jobs before come first
  WebpAnimationWriter writer(options.width, options.height);
  std::future<void> encoding;  // frame k is encoded on the other core while frame k+1 draws
  const auto encoded = [&] {
    if (encoding.valid()) writingImage(options.output, [&] { encoding.get(); });
  };
  const bool progress = showProgress();
  const std::vector<glm::quat>& orientations = planned.orientations;
  ViewSettings view = planned.staged.view;
  for (std::size_t i = 0; i < orientations.size(); ++i) {
    Image pixels = drawFrame(options, planned, view, i);
    encoded();
    encoding = std::async(std::launch::async,
                          [&writer, frame = std::move(pixels), ms = planned.durationsMs[i]] { writer.add(frame, ms); });
    if (progress) std::cerr << "\rquatview: frame " << (i + 1) << "/" << orientations.size() << std::flush;
  }
  encoded();
  if (progress) std::cerr << "\n";
  writeImage(options.output, writer);
  printVerbose("wrote " + options.output);
  for (std::size_t i = 0; i < orientations.size(); ++i)
    std::cout << frameLine(options.output + "#" + std::to_string(i), orientations[i],
                           planned.times.empty() ? nullptr : &planned.times[i])
              << "\n";
  std::cout.flush();
}

void RenderSession::writeSingle(const RenderOptions& options, const ViewSettings& view, std::size_t tag) {
  Renderer& renderer = gl_->renderer;
  const Shading shading = options.view.shading;
  // 16-bit normals come from the float pass, as the coordinates always do.
  const bool floatPass = shading == Shading::Coordinates || (shading == Shading::Normals && options.bits == 16);
  const bool toStdout = options.output == kStandardStream;
  const StepTimer timer;
  if (floatPass || !options.depth.empty()) {
    collectInto(true);  // the images queued before are reported first: stdout stays in job order
    const MeasuredFrame frame = renderer.renderMeasured(view, options.width, options.height, shading);
    timer.done("drew the float pass, " + std::to_string(options.width) + "x" + std::to_string(options.height));
    if (floatPass) writeCoordinates(options.output, frame.coordinates, options.bits);
    if (!options.depth.empty()) writeImage(options.depth, frame.depth);
    if (!options.depth.empty()) printVerbose("wrote " + options.depth);
    if (floatPass) {
      printVerbose("wrote " + (toStdout ? std::string("the PNG to standard output") : options.output));
      if (jobs_ == Jobs::Many) std::cout << options.output << std::endl;
      printPicks(options, view);
      return;
    }
  }
  Image pixels = drawColour(options, view);
  if (!options.picks.empty()) {
    collectInto(true);  // the lines follow what was queued before
    printPicks(options, view);
  }
  if (toStdout) {  // encoded whole in memory, then written: complete or not at all, and nothing else on stdout
    collectInto(true);
    const StepTimer writing;
    writeImage(options.output, pixels);
    writing.done("wrote the PNG to standard output");
    return;
  }
  queue_.push(options.output, std::move(pixels), jobs_ == Jobs::Many ? options.output : "", tag);
}

void RenderSession::printPicks(const RenderOptions& options, const ViewSettings& view) {
  if (options.picks.empty()) return;
  const Scene& scene = gl_->scene->scene;
  Selection selection;
  selection.setMeasuring(options.measure);
  for (const glm::ivec2& pixel : options.picks) {
    const Pick pick{pixel.x, pixel.y, gl_->renderer.pick(view, options.width, options.height, pixel.x, pixel.y)};
    std::cout << pickJson(scene, pick) << "\n";
    if (const std::optional<Measurement> m = selection.add(pick)) std::cout << measurementJson(*m) << "\n";
  }
  std::cout.flush();
}

Image RenderSession::drawColour(const RenderOptions& options, const ViewSettings& view) {
  Renderer& renderer = gl_->renderer;
  const StepTimer drawing;
  renderer.render(view, options.width, options.height);
  Image pixels = renderer.readPixels();
  drawing.done("drew " + std::to_string(options.width) + "x" + std::to_string(options.height));
  return pixels;
}

Image RenderSession::renderImage(const RenderOptions& options) {
  if (options.sequence() || !options.depth.empty() || options.bits != 8)
    throw std::logic_error("renderImage draws one 8-bit image");
  const Staged staged = stage(options);
  if (options.view.shading != Shading::Coordinates) return drawColour(options, staged.view);
  // The float pass in 8 bits, as writeSingle writes it.
  const MeasuredFrame frame =
      gl_->renderer.renderMeasured(staged.view, options.width, options.height, Shading::Coordinates);
  return coordinatesImage8(frame.coordinates);
}

RenderSession::Measured RenderSession::measure(const RenderOptions& options) {
  if (!options.motion.animation.empty()) throw std::logic_error("measure reads the rest pose");
  const Staged staged = stage(options);
  MeasuredFrame frame = gl_->renderer.renderMeasured(staged.view, options.width, options.height);
  const Scene& scene = gl_->scene->scene;
  const ViewCamera drawn =
      viewCamera(scene, restPose(scene), scene.framing, staged.view, options.width, options.height);
  Measured measured;
  measured.coordinates = std::move(frame.coordinates);
  measured.depth = std::move(frame.depth);
  measured.camera.bounds = scene.framing.bounds;
  measured.camera.beforeTurn = drawn.beforeTurn;
  measured.camera.afterTurn = drawn.afterTurn;
  measured.camera.projection = drawn.projection;
  measured.camera.orthographic = drawn.orthographic;
  return measured;
}

void RenderSession::collectInto(bool all) {
  bool printed = false;
  for (const PngWriteQueue::Written& written : queue_.takeWritten(all)) {
    if (written.error) {
      failures_.push_back({written.tag, written.error});
    } else {
      printVerbose("wrote " + written.path);
      if (written.line.empty()) continue;
      std::cout << written.line << "\n";
      printed = true;
    }
  }
  if (printed) std::cout.flush();  // a reader of a batch's stdout sees each job as it is written
}

std::vector<RenderSession::Failure> RenderSession::collect(bool all) {
  collectInto(all);
  return std::exchange(failures_, {});
}

}  // namespace quatview
