#pragma once
// PNG encoding on a worker thread, so a sequence renders frame k+1 while frame k is encoded: the
// two slow steps of a snapshot run on both cores. Bounded: at most `depth` images wait.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

#include "image/image.h"

namespace quatview {

class PngWriteQueue {
 public:
  explicit PngWriteQueue(std::size_t depth = 2);
  ~PngWriteQueue();  // finishes the queued writes (errors are dropped: call finish() to see them)
  PngWriteQueue(const PngWriteQueue&) = delete;
  PngWriteQueue& operator=(const PngWriteQueue&) = delete;

  // Queues `image` for `path`; waits while `depth` images are queued. Rethrows an earlier write's
  // failure (ImageError "PATH: reason", or writePng's InputError/SystemError as thrown), so a failing disk
  // stops the sequence at once. Every frame goes through writePng, so through an AtomicFile.
  void push(std::string path, Image image);
  // Waits for every queued write; rethrows the first failure.
  void finish();

 private:
  void run();
  void rethrowIfFailed();

  const std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::string, Image>> queue_;
  bool busy_ = false, stopping_ = false;
  std::exception_ptr error_;
  std::thread worker_;
};

}  // namespace quatview
