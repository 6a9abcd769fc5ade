#include "core/render/frame_pipeline.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace gaitapp {
namespace {

// Frames are consumed in order, on another thread, with only `slots` buffers in use.
TEST(FramePipeline, ConsumesInOrderOnItsOwnThreadWithBoundedBuffers) {
  std::vector<int> seen;
  std::vector<const uint8_t*> buffers;
  std::thread::id consumer;
  FramePipeline p(
      [&](const Image& f) {
        consumer = std::this_thread::get_id();
        seen.push_back(f.rgb[0] | f.rgb[1] << 8);
        if (std::find(buffers.begin(), buffers.end(), f.rgb.data()) == buffers.end()) buffers.push_back(f.rgb.data());
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      },
      2);
  for (int i = 0; i < 50; ++i) {
    Image& f = p.acquire();
    if (f.width == 0) f = Image(4, 2);
    f.rgb[0] = static_cast<uint8_t>(i & 255);
    f.rgb[1] = static_cast<uint8_t>(i >> 8);
    p.submit();
  }
  p.finish();
  ASSERT_EQ(seen.size(), 50u);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(seen[i], i);
  EXPECT_EQ(buffers.size(), 2u);
  EXPECT_NE(consumer, std::this_thread::get_id());
  EXPECT_GT(p.consumeMs(), 0);
}

// The consumer's exception comes back to the producer, and nothing is consumed after it.
TEST(FramePipeline, ConsumerErrorIsRethrown) {
  std::atomic<int> consumed{0};
  FramePipeline p(
      [&](const Image&) {
        if (++consumed == 3) throw std::runtime_error("disk full");
      },
      2);
  bool thrown = false;
  try {
    for (int i = 0; i < 100; ++i) {
      p.acquire();
      p.submit();
    }
    p.finish();
  } catch (const std::runtime_error& e) {
    thrown = true;
    EXPECT_STREQ(e.what(), "disk full");
  }
  EXPECT_TRUE(thrown);
  EXPECT_EQ(consumed.load(), 3);
}

// Destroying an unfinished pipeline (an exception in the producer) does not hang.
TEST(FramePipeline, DestroyedWithoutFinish) {
  std::atomic<int> consumed{0};
  {
    FramePipeline p([&](const Image&) { ++consumed; }, 3);
    for (int i = 0; i < 3; ++i) {
      p.acquire();
      p.submit();
    }
  }
  EXPECT_LE(consumed.load(), 3);
}

}  // namespace
}  // namespace gaitapp
