#pragma once
// One worker thread that does queued jobs in order while the caller's thread makes the next ones (the PNG
// writes of a sequence, the checks of suite cases). Bounded: at most `depth` jobs wait, push blocks while
// they do. Every job's outcome comes back in the order it was pushed, for the caller to take.
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace quatview {

template <typename Job, typename Outcome>
class WorkQueue {
 public:
  // `work` runs on the worker thread, one job at a time and outside the lock; it must not throw (a job's
  // failure is part of its outcome). A job is destroyed before its outcome is stored.
  WorkQueue(std::size_t depth, std::function<Outcome(Job&)> work)
      : depth_(depth ? depth : 1), work_(std::move(work)), worker_([this] { run(); }) {}
  ~WorkQueue() {  // finishes the queued jobs (outcomes not taken are dropped)
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }
  WorkQueue(const WorkQueue&) = delete;
  WorkQueue& operator=(const WorkQueue&) = delete;

  // Queues `job`; waits while `depth` jobs are queued and not started.
  void push(Job job) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return queue_.size() < depth_; });
    queue_.push_back(std::move(job));
    changed_.notify_all();
  }
  // The outcomes finished since the last call, in push order; with `all`, waits for every queued job.
  std::vector<Outcome> take(bool all = false) {
    std::unique_lock<std::mutex> lock(mutex_);
    if (all) changed_.wait(lock, [this] { return queue_.empty() && !busy_; });
    return std::exchange(done_, {});
  }
  // Drops the queued jobs not yet started for which `dropped(job)` is true.
  template <typename Predicate>
  void drop(Predicate dropped) {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.erase(std::remove_if(queue_.begin(), queue_.end(), dropped), queue_.end());
    changed_.notify_all();
  }

 private:
  Outcome finish(Job job) { return work_(job); }  // `job` is gone when this returns

  void run() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      changed_.wait(lock, [this] { return !queue_.empty() || stopping_; });
      if (queue_.empty()) return;  // stopping, nothing left
      Job job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
      changed_.notify_all();  // a slot is free
      lock.unlock();
      Outcome outcome = finish(std::move(job));
      lock.lock();
      busy_ = false;
      done_.push_back(std::move(outcome));
      changed_.notify_all();
    }
  }

  const std::size_t depth_;
  const std::function<Outcome(Job&)> work_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  std::vector<Outcome> done_;
  bool busy_ = false, stopping_ = false;
  std::thread worker_;  // last: it starts once the rest is made
};

}  // namespace quatview
