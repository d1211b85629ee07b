#include "image/png_write_queue.h"

#include <algorithm>
#include <utility>

#include "image/image_sink.h"

namespace quatview {

PngWriteQueue::PngWriteQueue(std::size_t depth) : depth_(depth ? depth : 1), worker_([this] { run(); }) {}

PngWriteQueue::~PngWriteQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void PngWriteQueue::push(std::string path, Image image, std::string line, std::size_t tag) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < depth_; });
  queue_.push_back({std::move(path), std::move(image), std::move(line), tag});
  changed_.notify_all();
}

std::vector<PngWriteQueue::Written> PngWriteQueue::takeWritten(bool all) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (all) changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
  return std::exchange(written_, {});
}

void PngWriteQueue::cancel(std::size_t tag) {
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.erase(std::remove_if(queue_.begin(), queue_.end(), [tag](const Job& job) { return job.tag == tag; }),
               queue_.end());
  changed_.notify_all();
}

void PngWriteQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, nothing left
    Job job = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    try {
      writeImage(job.path, job.image);
    } catch (...) {  // SystemError, InputError (a target that is not a regular file), bad_alloc
      failure = std::current_exception();
    }
    job.image = Image();  // the pixels are freed before the lock is taken again
    lock.lock();
    busy_ = false;
    written_.push_back({std::move(job.path), std::move(job.line), job.tag, failure});
    changed_.notify_all();
  }
}

}  // namespace quatview
