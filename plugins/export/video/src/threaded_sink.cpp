// The FrameSink of every kind: a bounded queue in front of an encoder on a thread of its own.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "signwright/export_video/frame_encoder.hpp"

namespace signwright::export_video {
namespace {

class ThreadedSink final : public plugin::FrameSink {
 public:
  ThreadedSink(std::unique_ptr<FrameEncoder> encoder, int width, int height, std::size_t capacity)
      : encoder_(std::move(encoder)), width_(width), height_(height), capacity_(capacity) {}

  void start() {
    thread_ = std::thread([this] { run(); });
  }

  ~ThreadedSink() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    changed_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  Status add(plugin::Image frame) noexcept override {
    return plugin::guarded("add", [&]() -> Status {
      if (frame.width != width_ || frame.height != height_ ||
          frame.rgba.size() !=
              static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4) {
        return Error{"frame " + std::to_string(added_) + ": " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " with " + std::to_string(frame.rgba.size()) +
                     " bytes, not the clip's " + std::to_string(width_) + "x" +
                     std::to_string(height_) + " RGBA"};
      }
      std::unique_lock lock(mutex_);
      if (closing_) return Error{"the sink is finished; no frame can be added"};
      changed_.wait(lock, [&] { return queue_.size() < capacity_ || failure_ || stopped_; });
      if (failure_) return *failure_;
      if (stopped_) return Error{"the encoder stopped"};
      queue_.push_back(std::move(frame));
      ++added_;
      lock.unlock();
      changed_.notify_all();
      return {};
    });
  }

  Status finish() noexcept override {
    return plugin::guarded("finish", [&]() -> Status {
      {
        std::lock_guard lock(mutex_);
        if (closing_) return Error{"the sink is finished already"};
        closing_ = true;
      }
      changed_.notify_all();
      if (thread_.joinable()) thread_.join();
      std::lock_guard lock(mutex_);
      if (failure_) return *failure_;
      if (added_ == 0) return Error{"no frames were added"};
      return {};
    });
  }

 private:
  void fail(Error error) {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::move(error);
  }

  void run() {
    try {
      for (;;) {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return stopping_ || closing_ || !queue_.empty(); });
        if (stopping_) break;
        if (queue_.empty()) {
          // closing_ and everything encoded.
          const bool any = added_ > 0;
          lock.unlock();
          if (any) {
            if (Status done = encoder_->finish(); !done.ok()) fail(done.error());
          }
          break;
        }
        plugin::Image frame = std::move(queue_.front());
        queue_.pop_front();
        lock.unlock();
        changed_.notify_all();
        if (Status encoded = encoder_->encode(frame); !encoded.ok()) {
          fail(encoded.error());
          break;
        }
      }
    } catch (const std::exception& e) {
      fail(Error{std::string("the encoder failed: ") + e.what()});
    } catch (...) {
      fail(Error{"the encoder failed"});
    }
    {
      std::lock_guard lock(mutex_);
      stopped_ = true;
      queue_.clear();
    }
    changed_.notify_all();
  }

  std::unique_ptr<FrameEncoder> encoder_;
  const int width_;
  const int height_;
  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<plugin::Image> queue_;
  std::size_t added_ = 0;
  bool closing_ = false;   // finish() was called
  bool stopping_ = false;  // the sink is being destroyed
  bool stopped_ = false;   // the thread ended
  std::optional<Error> failure_;
  std::thread thread_;
};

}  // namespace

Result<std::unique_ptr<plugin::FrameSink>> threadedSink(std::unique_ptr<FrameEncoder> encoder,
                                                        int width, int height,
                                                        std::size_t queueFrames) {
  if (!encoder) return Error{"no encoder"};
  if (queueFrames == 0) return Error{"the queue holds no frames"};
  auto sink = std::make_unique<ThreadedSink>(std::move(encoder), width, height, queueFrames);
  sink->start();
  return std::unique_ptr<plugin::FrameSink>(std::move(sink));
}

}  // namespace signwright::export_video
