#include "engine/latest_slot.h"

#include <gtest/gtest.h>

#include <thread>

TEST(LatestSlot, is_empty_until_a_value_is_published) {
  bath::LatestSlot<int> slot;
  EXPECT_EQ(slot.latest(), nullptr);
  slot.publish(std::make_shared<const int>(7));
  ASSERT_NE(slot.latest(), nullptr);
  EXPECT_EQ(*slot.latest(), 7);
}

TEST(LatestSlot, consumer_always_sees_the_newest_value_and_never_a_torn_one) {
  bath::LatestSlot<std::pair<int, int>> slot;
  std::atomic<bool> done{false};
  std::thread producer([&] {
    for (int i = 0; i < 20000; ++i) slot.publish(std::make_shared<const std::pair<int, int>>(i, -i));
    done = true;
  });
  int last = -1;
  while (!done) {
    if (auto v = slot.latest()) {
      EXPECT_EQ(v->first, -v->second);
      EXPECT_GE(v->first, last);
      last = v->first;
    }
  }
  producer.join();
  EXPECT_EQ(slot.latest()->first, 19999);
}
