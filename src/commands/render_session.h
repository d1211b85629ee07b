#pragma once
// What renders `quatview render` jobs: one offscreen context and renderer for every job of the process
// (so shader variants compile once), the models and image lights already loaded (scene_cache.h), and
// the PNG encoder on the other core. The single render, sequences and the batch all go through
// renderJob: one code path.
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "cli/options.h"
#include "commands/scene_cache.h"
#include "host/offscreen_host.h"
#include "image/png_write_queue.h"
#include "render/renderer.h"
#include "verify/pixel_orientation.h"

namespace quatview {

// The one place that makes the offscreen context (render, sequences, batch, verify): the host factory's
// choice for `--backend`.
std::unique_ptr<OffscreenHost> createRenderHost(Backend backend);

// The size asked for against what the context can draw (known only once it exists): InputError (exit 2)
// naming the maximum, rather than an incomplete framebuffer.
void requireSupportedSize(const OffscreenHost& host, const Renderer& renderer, int width, int height);

class RenderSession {
 public:
  // A job's image that could not be written: the job's tag and the error (SystemError or InputError).
  struct Failure {
    std::size_t tag;
    std::exception_ptr error;
  };

  // What the session renders. One: a lone `render` (one job: a single image or a sequence); its model is
  // not cached, and its vertex data and texels are freed once uploaded (scene.h, releaseUploadedData).
  // Many: a batch; models are cached, and a single image's path is printed on stdout when it is written.
  // A sequence prints `PATH W,X,Y,Z [t=T]` for every frame written, in both (`PATH#K ...` for frame K of
  // an animated WebP, once the file is written).
  enum class Jobs { One, Many };
  explicit RenderSession(Jobs jobs);
  ~RenderSession();
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  // Renders one job checked by the option parser: a single image (and its --depth) or a sequence. PNGs
  // are queued for encoding, so they may still be on their way when it returns. Throws InputError for a
  // bad job (track, model, camera, animation, size) and SystemError when there is no GL or a frame of
  // this sequence could not be written (the sequence stops).
  void renderJob(const RenderOptions& options, std::size_t tag = 0);

  // The one image renderJob would write for `options` (not a sequence, no --depth, 8 bits), drawn the same
  // way and kept in memory (`quatview test` compares it). Throws as renderJob.
  Image renderImage(const RenderOptions& options);

  // The frames renderJob would write for a sequence (`options.sequence()`), drawn by the same frame loop and
  // kept in memory (`quatview test` compares them frame by frame), with the durations an animated WebP of
  // them shows each frame for. Throws as renderJob, and InputError when the frames together would take
  // more than `maxBytes` (checked before the first is drawn).
  struct Frames {
    std::vector<Image> images;
    std::vector<int> durationsMs;
  };
  Frames renderFrames(const RenderOptions& options, std::uint64_t maxBytes);

  // The coordinates and depth of the job's view at its rest pose and the camera they were drawn with:
  // what reading the orientation back from the pixels needs (verify/pixel_orientation.h).
  struct Measured {
    FloatImage coordinates, depth;
    PixelCamera camera;
  };
  Measured measure(const RenderOptions& options);

  // Prints the stdout line of every image written since the last call (waits for all with `all`) and
  // returns the writes that failed, in order.
  std::vector<Failure> collect(bool all = false);

  // Whether the context exists (the first job made it).
  bool started() const { return gl_ != nullptr; }

 private:
  struct Gl;
  // A job's view with its camera and variant resolved, and the animation that poses it (posed already
  // for a single image).
  struct Staged {
    ViewSettings view;
    int animation;
    const Animation* played;
  };
  // A sequence's frames: the staged view, and what each frame shows.
  struct Planned {
    Staged staged;
    int count;
    std::vector<glm::quat> orientations;
    std::vector<double> times;  // the file's animation time of each frame; empty without an animation
    std::vector<int> durationsMs;
  };
  void prepare(const RenderOptions& options);
  Staged stage(const RenderOptions& options);
  Planned plan(const RenderOptions& options);
  // Frame k of the sequence drawn and read back (the view turned to its orientation).
  Image drawFrame(const RenderOptions& options, const Planned& planned, ViewSettings& view, std::size_t k);
  Image drawColour(const RenderOptions& options, const ViewSettings& view);
  void writeSingle(const RenderOptions& options, const ViewSettings& view, std::size_t tag);
  // --pick (and --measure): one JSON line per pick and per pair, through the frame just drawn's camera.
  void printPicks(const RenderOptions& options, const ViewSettings& view);
  // A sequence as one animated WebP, written whole once every frame is encoded; then the frame lines
  // (`PATH#K W,X,Y,Z [t=T]`).
  void writeAnimation(const RenderOptions& options, const Planned& planned);
  void collectInto(bool all);

  const Jobs jobs_;
  ModelCache models_;
  EnvironmentCache environments_;
  std::shared_ptr<LoadedScene> drawnOnce_;  // Jobs::One: the model, uncached (its arrays are freed)
  std::unique_ptr<Gl> gl_;
  PngWriteQueue queue_;
  std::vector<Failure> failures_;
};

}  // namespace quatview
