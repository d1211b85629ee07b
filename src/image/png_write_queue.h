#pragma once
// PNG encoding on a worker thread, so frame k+1 draws while frame k is encoded: the two slow steps of a
// snapshot run on both cores. Bounded: at most `depth` images wait. Every image's outcome comes back in
// the order it was queued (takeWritten), so the caller decides what a failure stops: a sequence stops,
// a batch fails one job and goes on.
#include <cstddef>
#include <exception>
#include <string>
#include <vector>

#include "core/work_queue.h"
#include "image/image.h"

namespace quatview {

class PngWriteQueue {
 public:
  // One image's outcome: the caller's tag and line as pushed, and writeImage's failure as thrown
  // (image_sink.h: SystemError "PATH: cannot write: <reason>", InputError for a target that is not a
  // regular file), or nullptr when the file was written.
  struct Written {
    std::string path, line;
    std::size_t tag = 0;
    std::exception_ptr error;
  };

  // Its destructor finishes the queued writes (outcomes not taken are dropped).
  explicit PngWriteQueue(std::size_t depth = 2);

  // Queues `image` for `path`, a file (written by writeImage, image_sink.h, so as a PNG through an
  // AtomicFile); waits while `depth` images are queued. `line` and `tag` come back with the outcome.
  void push(std::string path, Image image, std::string line = "", std::size_t tag = 0);
  // The outcomes finished since the last call, in push order; with `all`, waits for every queued image.
  std::vector<Written> takeWritten(bool all = false);
  // Drops the queued images of `tag` not yet started (a failed sequence writes no more frames).
  void cancel(std::size_t tag);

 private:
  struct Job {
    std::string path;
    Image image;
    std::string line;
    std::size_t tag;
  };
  static Written write(Job& job);

  WorkQueue<Job, Written> queue_;
};

}  // namespace quatview
