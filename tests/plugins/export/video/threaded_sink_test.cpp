// The threaded FrameSink: frames reach the encoder on its thread, in order; its failures come
// back; a sink destroyed unfinished stops.
#include "signwright/export_video/frame_encoder.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

namespace signwright::export_video {
namespace {

plugin::Image image(int width, int height, std::uint8_t value) {
  plugin::Image frame;
  frame.width = width;
  frame.height = height;
  frame.rgba.assign(static_cast<std::size_t>(width * height * 4), value);
  return frame;
}

// Records the first byte of each frame and the thread it was encoded on; waits for `gate` before
// the first frame; fails at frame `failAt` (-1: never).
struct Recording {
  std::mutex mutex;
  std::vector<int> values;
  std::vector<std::thread::id> threads;
  std::atomic<int> entered{0};  // encode() calls begun
  std::atomic<bool> finished{false};
  std::atomic<bool> destroyed{false};
};

class RecordingEncoder final : public FrameEncoder {
 public:
  RecordingEncoder(Recording& recording, std::shared_future<void> gate, int failAt)
      : recording_(recording), gate_(std::move(gate)), failAt_(failAt) {}
  ~RecordingEncoder() override { recording_.destroyed = true; }
  Status encode(const plugin::Image& frame) override {
    ++recording_.entered;
    gate_.wait();
    std::lock_guard lock(recording_.mutex);
    if (static_cast<int>(recording_.values.size()) == failAt_) return Error{"disk full"};
    recording_.values.push_back(frame.rgba.front());
    recording_.threads.push_back(std::this_thread::get_id());
    return {};
  }
  Status finish() override {
    recording_.finished = true;
    return {};
  }

 private:
  Recording& recording_;
  std::shared_future<void> gate_;
  int failAt_;
};

TEST(ThreadedSink, FramesAreEncodedInOrderOnTheSinksThreadAfterAddReturns) {
  Recording recording;
  std::promise<void> open;
  auto sink = threadedSink(
      std::make_unique<RecordingEncoder>(recording, open.get_future().share(), -1), 4, 2);
  ASSERT_TRUE(sink) << sink.error().message;
  // add() returns while the encoder still waits: the frames are queued.
  ASSERT_TRUE((*sink)->add(image(4, 2, 1)).ok());
  ASSERT_TRUE((*sink)->add(image(4, 2, 2)).ok());
  {
    std::lock_guard lock(recording.mutex);
    EXPECT_TRUE(recording.values.empty());
  }
  open.set_value();
  for (std::uint8_t v = 3; v <= 20; ++v) ASSERT_TRUE((*sink)->add(image(4, 2, v)).ok());
  ASSERT_TRUE((*sink)->finish().ok());
  EXPECT_TRUE(recording.finished);
  std::vector<int> expected;
  for (int v = 1; v <= 20; ++v) expected.push_back(v);
  EXPECT_EQ(recording.values, expected);
  for (std::thread::id id : recording.threads) EXPECT_NE(id, std::this_thread::get_id());
  // Nothing more after finish().
  EXPECT_FALSE((*sink)->add(image(4, 2, 0)).ok());
  EXPECT_FALSE((*sink)->finish().ok());
}

TEST(ThreadedSink, AddWaitsWhileTheQueueIsFull) {
  Recording recording;
  std::promise<void> open;
  auto sink = threadedSink(
      std::make_unique<RecordingEncoder>(recording, open.get_future().share(), -1), 4, 2, 2);
  ASSERT_TRUE(sink);
  // The encoder takes frame 1 and waits; frames 2 and 3 fill the queue of two.
  ASSERT_TRUE((*sink)->add(image(4, 2, 1)).ok());
  while (recording.entered.load() == 0) std::this_thread::yield();
  // (EXPECT, not ASSERT, until the gate opens: a sink destroyed while its encoder waits would
  // hang.)
  EXPECT_TRUE((*sink)->add(image(4, 2, 2)).ok());
  EXPECT_TRUE((*sink)->add(image(4, 2, 3)).ok());
  auto fourth = std::async(std::launch::async, [&] { return (*sink)->add(image(4, 2, 4)); });
  EXPECT_EQ(fourth.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);
  open.set_value();
  EXPECT_TRUE(fourth.get().ok());
  ASSERT_TRUE((*sink)->finish().ok());
  EXPECT_EQ(recording.values, (std::vector<int>{1, 2, 3, 4}));
}

TEST(ThreadedSink, AFrameOfAnotherSizeIsRefusedNamingBoth) {
  Recording recording;
  std::promise<void> open;
  open.set_value();
  auto sink = threadedSink(
      std::make_unique<RecordingEncoder>(recording, open.get_future().share(), -1), 4, 2);
  ASSERT_TRUE(sink);
  Status wrong = (*sink)->add(image(2, 4, 0));
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.error().message, "frame 0: 2x4 with 32 bytes, not the clip's 4x2 RGBA");
  plugin::Image short_ = image(4, 2, 0);
  short_.rgba.pop_back();
  EXPECT_FALSE((*sink)->add(short_).ok());
}

TEST(ThreadedSink, TheEncodersFailureComesBackFromAddAndFinish) {
  Recording recording;
  std::promise<void> open;
  open.set_value();
  auto sink = threadedSink(
      std::make_unique<RecordingEncoder>(recording, open.get_future().share(), 3), 4, 2);
  ASSERT_TRUE(sink);
  Status added;
  for (int i = 0; i < 50 && added.ok(); ++i) added = (*sink)->add(image(4, 2, 9));
  ASSERT_FALSE(added.ok());
  EXPECT_EQ(added.error().message, "disk full");
  Status finished = (*sink)->finish();
  ASSERT_FALSE(finished.ok());
  EXPECT_EQ(finished.error().message, "disk full");
  EXPECT_FALSE(recording.finished);
  EXPECT_EQ(recording.values.size(), 3u);
}

TEST(ThreadedSink, DestroyedUnfinishedItStopsWithoutFinishingTheEncoder) {
  Recording recording;
  std::promise<void> open;
  auto sink = threadedSink(
      std::make_unique<RecordingEncoder>(recording, open.get_future().share(), -1), 4, 2, 2);
  ASSERT_TRUE(sink);
  for (std::uint8_t v = 0; v < 3; ++v) ASSERT_TRUE((*sink)->add(image(4, 2, v)).ok());
  open.set_value();
  sink->reset();
  EXPECT_TRUE(recording.destroyed);
  EXPECT_FALSE(recording.finished);
  EXPECT_LE(recording.values.size(), 3u);
}

}  // namespace
}  // namespace signwright::export_video
