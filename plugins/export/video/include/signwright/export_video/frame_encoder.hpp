#pragma once
// An encoder of a frame export, and the FrameSink that runs one on a thread of its own behind a
// bounded queue, so that the host draws frame N+1 while frame N is converted and encoded.

#include <cstddef>
#include <memory>

#include "signwright/kernel/plugin/exporter.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::export_video {

// Used on one thread at a time: encode() once per frame in order, then finish() once. Destroying
// it without finish() releases everything and leaves the output unfinished.
class FrameEncoder {
 public:
  virtual ~FrameEncoder() = default;
  virtual Status encode(const plugin::Image& frame) = 0;
  virtual Status finish() = 0;
};

// The frames a sink holds before add() waits for the encoder.
inline constexpr std::size_t kDefaultQueueFrames = 3;

// A FrameSink that checks each frame's size (width x height, RGBA) and hands it to `encoder` on
// the sink's thread. add() answers the encoder's first failure once it happened; finish() drains
// the queue, finishes the encoder and answers any failure; the destructor stops the thread
// without encoding what is still queued.
Result<std::unique_ptr<plugin::FrameSink>> threadedSink(
    std::unique_ptr<FrameEncoder> encoder, int width, int height,
    std::size_t queueFrames = kDefaultQueueFrames);

}  // namespace signwright::export_video
