// Gesture documents (signwright.gesture/1): bytes and structured inputs (fuzz_generate.hpp);
// an accepted gesture is also played frame by frame, as `gesture frames` does.
#include <cstdint>

#include "fuzz_generate.hpp"
#include "signwright/kernel/gesture.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace signwright;
  static const std::string seed = gestureToJson(Gesture::makeDefault()).dump(1);
  const auto gesture = fuzz::readAndWriteAgain(
      fuzz::structuredDocument(data, size, seed),
      [](const std::string& text) { return parseGesture(text); },
      [](const Gesture& read) { return gestureToJson(read).dump(); }, "gesture");
  if (!gesture) return 0;
  // Playing is bounded by the time limit: at most an hour of frames at a low rate.
  const auto frames = playbackFrames(*gesture, 2.0);
  if (frames.size() > 2 * static_cast<std::size_t>(kMaxGestureSeconds) + 2)
    fuzz::failed("gesture", "more frames than the time limit allows");
  return 0;
}
