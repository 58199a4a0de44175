// The two engine/GUI channels: the SPSC command queue and the triple-buffer snapshot slot.
#include "engine/spsc_queue.h"
#include "engine/triple_buffer.h"

#include <gtest/gtest.h>

#include <thread>

namespace bath {
namespace {

TEST(SpscQueue, PopsInPushOrderAndRefusesWhenFull) {
  SpscQueue<int, 4> q;
  EXPECT_FALSE(q.pop().has_value());
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(q.push(i));
  EXPECT_FALSE(q.push(99)) << "a full queue must refuse, not block or overwrite";
  for (int i = 0; i < 4; ++i) EXPECT_EQ(q.pop().value(), i);
  EXPECT_FALSE(q.pop().has_value());
}

TEST(SpscQueue, DeliversEveryItemInOrderAcrossTwoThreads) {
  SpscQueue<std::uint64_t, 64> q;
  constexpr std::uint64_t kN = 200000;
  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kN;)
      if (q.push(i)) ++i;
  });
  std::uint64_t expected = 0;
  while (expected < kN) {
    if (auto v = q.pop()) {
      ASSERT_EQ(*v, expected);
      ++expected;
    }
  }
  producer.join();
}

TEST(TripleBuffer, ReaderGetsNothingBeforeTheFirstPublishThenTheNewestValue) {
  TripleBuffer<int> tb;
  int v = -1;
  EXPECT_FALSE(tb.read(&v));
  tb.back() = 1;
  tb.publish();
  tb.back() = 2;
  tb.publish();
  ASSERT_TRUE(tb.read(&v));
  EXPECT_EQ(v, 2);
  ASSERT_TRUE(tb.read(&v));
  EXPECT_EQ(v, 2) << "without a new publish the reader keeps the last value";
}

TEST(TripleBuffer, ReaderNeverSeesATornValueOrGoesBackwards) {
  struct Pair {
    std::uint64_t a = 0, b = 0;
  };
  TripleBuffer<Pair> tb;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t i = 1; i <= 300000; ++i) {
      tb.back() = {i, ~i};
      tb.publish();
    }
    done = true;
  });
  std::uint64_t last = 0;
  Pair p;
  while (!done) {
    if (!tb.read(&p)) continue;
    ASSERT_EQ(p.b, ~p.a);
    ASSERT_GE(p.a, last);
    last = p.a;
  }
  writer.join();
  ASSERT_TRUE(tb.read(&p));
  EXPECT_EQ(p.a, 300000u);
}

}  // namespace
}  // namespace bath
