#pragma once
// A least-recently-used cache of shared, immutable values, bounded by count and by bytes: what a render
// session keeps of the models and environments it loaded. One thread only.
#include <cstddef>
#include <cstdint>
#include <list>
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

namespace quatview {

template <typename Value>
class LruCache {
 public:
  LruCache(std::size_t maxEntries, std::uint64_t maxBytes) : maxEntries_(maxEntries), maxBytes_(maxBytes) {}

  // The value kept under `key`, now the most recent; nullptr when there is none.
  std::shared_ptr<const Value> find(const std::string& key) {
    const auto found = index_.find(key);
    if (found == index_.end()) return nullptr;
    order_.splice(order_.begin(), order_, found->second);
    return found->second->value;
  }

  // Keeps `value` (costing `bytes`) as the most recent, replacing any under `key`, then drops the least
  // recent ones until both bounds hold. A value larger than the byte bound by itself is not kept.
  void insert(const std::string& key, std::shared_ptr<const Value> value, std::uint64_t bytes) {
    erase(key);
    if (bytes > maxBytes_ || maxEntries_ == 0) return;
    order_.push_front({key, std::move(value), bytes});
    index_[key] = order_.begin();
    bytes_ += bytes;
    while (order_.size() > maxEntries_ || bytes_ > maxBytes_) erase(order_.back().key);
  }

  std::size_t size() const { return order_.size(); }
  std::uint64_t bytes() const { return bytes_; }

 private:
  struct Entry {
    std::string key;
    std::shared_ptr<const Value> value;
    std::uint64_t bytes;
  };

  void erase(const std::string& key) {
    const auto found = index_.find(key);
    if (found == index_.end()) return;
    bytes_ -= found->second->bytes;
    order_.erase(found->second);
    index_.erase(found);
  }

  const std::size_t maxEntries_;
  const std::uint64_t maxBytes_;
  std::uint64_t bytes_ = 0;
  std::list<Entry> order_;  // most recent first
  std::unordered_map<std::string, typename std::list<Entry>::iterator> index_;
};

}  // namespace quatview
