#include "image/png_write_queue.h"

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

void PngWriteQueue::rethrowIfFailed() {
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void PngWriteQueue::push(std::string path, Image image) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < depth_ || error_; });
  rethrowIfFailed();
  queue_.emplace_back(std::move(path), std::move(image));
  changed_.notify_all();
}

void PngWriteQueue::finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && !busy_) || error_; });
  rethrowIfFailed();
}

void PngWriteQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
    if (queue_.empty()) return;  // stopping, nothing left
    auto [path, image] = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    std::exception_ptr failure;
    try {
      writePng(path, image);
    } catch (const ImageError& e) {
      failure = std::make_exception_ptr(ImageError(path + ": " + e.what()));
    } catch (...) {  // InputError (a target that is not a regular file), SystemError, bad_alloc: never terminate
      failure = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (failure && !error_) {
      error_ = failure;
      queue_.clear();  // the sequence stops; later frames are not written
    }
    changed_.notify_all();
  }
}

}  // namespace quatview
