// The render session's caches: least recently used first out, bounded by count and by bytes; and the
// model cache loads a file again once it changed.
#include "commands/lru_cache.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace quatview {
namespace {

std::shared_ptr<const int> value(int v) { return std::make_shared<const int>(v); }

TEST(LruCache, FindsWhatItKeeps) {
  LruCache<int> cache(4, 100);
  cache.insert("a", value(1), 10);
  ASSERT_NE(cache.find("a"), nullptr);
  EXPECT_EQ(*cache.find("a"), 1);
  EXPECT_EQ(cache.find("b"), nullptr);
}

TEST(LruCache, DropsTheLeastRecentPastTheCount) {
  LruCache<int> cache(2, 100);
  cache.insert("a", value(1), 1);
  cache.insert("b", value(2), 1);
  ASSERT_NE(cache.find("a"), nullptr);  // a is now more recent than b
  cache.insert("c", value(3), 1);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_NE(cache.find("a"), nullptr);
  EXPECT_EQ(cache.find("b"), nullptr);
  EXPECT_NE(cache.find("c"), nullptr);
}

TEST(LruCache, DropsTheLeastRecentPastTheBytes) {
  LruCache<int> cache(10, 100);
  cache.insert("a", value(1), 40);
  cache.insert("b", value(2), 40);
  cache.insert("c", value(3), 40);  // 120 > 100: a goes
  EXPECT_EQ(cache.find("a"), nullptr);
  EXPECT_NE(cache.find("b"), nullptr);
  EXPECT_EQ(cache.bytes(), 80u);
}

TEST(LruCache, KeepsNothingLargerThanItsBound) {
  LruCache<int> cache(10, 100);
  cache.insert("a", value(1), 50);
  cache.insert("huge", value(2), 101);
  EXPECT_EQ(cache.find("huge"), nullptr);
  EXPECT_NE(cache.find("a"), nullptr);  // and nothing was dropped for it
  EXPECT_EQ(cache.bytes(), 50u);
}

TEST(LruCache, ReplacesAKeyAndItsBytes) {
  LruCache<int> cache(10, 100);
  cache.insert("a", value(1), 60);
  cache.insert("a", value(2), 30);
  EXPECT_EQ(*cache.find("a"), 2);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_EQ(cache.bytes(), 30u);
}

TEST(LruCache, AValueOutlivesItsEviction) {
  LruCache<int> cache(1, 100);
  cache.insert("a", value(7), 1);
  const auto held = cache.find("a");
  cache.insert("b", value(8), 1);
  EXPECT_EQ(cache.find("a"), nullptr);
  EXPECT_EQ(*held, 7);  // a renderer drawing it keeps it alive
}

}  // namespace
}  // namespace quatview
