// The frame hand-over between the solver thread and the renderer (run under TSan in CI).
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "run/channel.hpp"

using rbcx::run::Channel;

// Lossless: a slow consumer still receives every item, in order.
TEST(Channel, LosslessModeLosesNothing) {
  Channel<std::vector<int>> ch(true, 2);
  std::thread producer([&] {
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(ch.publish(std::vector<int>(64, k)));
    ch.close();
  });
  std::vector<int> got;
  std::vector<int> item;
  while (ch.take(item)) {
    got.push_back(item.front());
    if (got.size() % 50 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  producer.join();
  ASSERT_EQ(got.size(), 200u);
  for (int k = 0; k < 200; ++k) EXPECT_EQ(got[static_cast<std::size_t>(k)], k);
  EXPECT_EQ(ch.dropped(), 0);
}

// Latest: the producer never waits; what the consumer misses is counted, and the newest wins.
TEST(Channel, LatestModeDropsOldFramesAndCountsThem) {
  Channel<int> ch(false);
  for (int k = 0; k < 10; ++k) ch.publish(int(k));
  int v = -1;
  ASSERT_TRUE(ch.take(v));
  EXPECT_EQ(v, 9);
  EXPECT_EQ(ch.dropped(), 9);
  ch.close();
  EXPECT_FALSE(ch.take(v));
}

// Closing wakes a producer blocked on a full channel (the renderer went away).
TEST(Channel, CloseReleasesABlockedProducer) {
  Channel<int> ch(true, 1);
  ch.publish(1);
  std::thread producer([&] { EXPECT_FALSE(ch.publish(2)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ch.close();
  producer.join();
}
