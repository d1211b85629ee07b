#include "image/png_write_queue.h"

#include <utility>

#include "image/image_sink.h"

namespace quatview {

PngWriteQueue::PngWriteQueue(std::size_t depth) : queue_(depth, write) {}

void PngWriteQueue::push(std::string path, Image image, std::string line, std::size_t tag) {
  queue_.push({std::move(path), std::move(image), std::move(line), tag});
}

std::vector<PngWriteQueue::Written> PngWriteQueue::takeWritten(bool all) { return queue_.take(all); }

void PngWriteQueue::cancel(std::size_t tag) {
  queue_.drop([tag](const Job& job) { return job.tag == tag; });
}

PngWriteQueue::Written PngWriteQueue::write(Job& job) {
  std::exception_ptr failure;
  try {
    writeImage(job.path, job.image);
  } catch (...) {  // SystemError, InputError (a target that is not a regular file), bad_alloc
    failure = std::current_exception();
  }
  return {std::move(job.path), std::move(job.line), job.tag, failure};
}

}  // namespace quatview
