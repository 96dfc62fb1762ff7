#pragma once
// A gesture is an ordered list of timed postures, vg = [(p0, t0), ..., (pn, tn)], with strictly
// increasing times. Edits are values (GestureEdit) and applying one returns its inverse, which is
// what an editor's undo stack stores.

#include <cstddef>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/posture_reference.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright {

enum class Interpolation : std::uint8_t {
  Smooth = 1,  // C1 and monotone between keys (no overshoot), easing in and out of holds
  Linear = 2,
};

// The latest time a keyframe may have (an hour): a gesture is played and sampled frame by frame,
// so a time of 1e12 s would ask for more frames than any memory holds.
inline constexpr double kMaxGestureSeconds = 3600.0;

struct Keyframe {
  double time = 0.0;  // seconds
  Posture posture = Posture::neutral();
};

struct Gesture {
  std::string name;
  Interpolation interpolation = Interpolation::Smooth;
  std::vector<Keyframe> keyframes;
  // What a lexicon entry carries along (note, source, approximation, id), kept unchanged so that
  // a gesture taken from `lexicon export` reads, plays and is written back with it.
  nlohmann::ordered_json metadata = nlohmann::ordered_json::object();

  // A new gesture: two neutral postures at 0 s and 2 s.
  static Gesture makeDefault();
  double startTime() const { return keyframes.empty() ? 0.0 : keyframes.front().time; }
  double endTime() const { return keyframes.empty() ? 0.0 : keyframes.back().time; }
};

// At least one keyframe, finite times >= 0, strictly increasing. The message names both keyframes:
// "keyframes[2] (1.5 s) must come after keyframes[1] (1.5 s)".
Status validateGesture(const Gesture& gesture);

// ---- Edits ---------------------------------------------------------------------------------

struct InsertKeyframe {
  Keyframe keyframe;  // placed in time order; refused if a keyframe already has that time
};
struct ReplaceKeyframe {
  std::size_t index = 0;
  Posture posture;
};
struct DeleteKeyframe {
  std::size_t index = 0;  // the last keyframe cannot be deleted
};
struct MoveKeyframe {
  std::size_t index = 0;
  double time = 0.0;  // new time; the keyframe may pass its neighbours (the order follows)
};
struct ShiftKeyframes {
  std::size_t from = 0;  // this keyframe and every later one move by `delta` seconds
  double delta = 0.0;
};
struct ScaleTime {
  double factor = 1.0;  // every time multiplied (> 0): slower or faster playback
};
using GestureEdit = std::variant<InsertKeyframe, ReplaceKeyframe, DeleteKeyframe, MoveKeyframe,
                                 ShiftKeyframes, ScaleTime>;

// Applies `edit`; on success returns the edit that undoes it. On failure the gesture is unchanged.
Result<GestureEdit> applyEdit(Gesture& gesture, const GestureEdit& edit);

// ---- Playback frames ---------------------------------------------------------------------------

inline constexpr double kDefaultFrameRate = 24.0;

struct Frame {
  std::size_t index = 0;
  double time = 0.0;  // the keyframe's own time on a keyframe frame, else index / fps
  int keyframe = -1;  // index of the keyframe this frame shows, -1 for an in-between
  bool isInBetween() const { return keyframe < 0; }
};

// Frame i covers [i / fps, (i + 1) / fps) from time 0; it shows the keyframe that falls inside it
// (the first, if several do) or else the in-between sampled at i / fps. The frames run up to the
// one that holds the last keyframe. Keyframes at 0, 1.5, 2.8 and 4.2 s at 24 fps give 101 frames,
// 97 of them in-betweens.
std::vector<Frame> playbackFrames(const Gesture& gesture,
                                  double framesPerSecond = kDefaultFrameRate);

// Makes the posture shown at `time` (an in-between, possibly edited by the user) a keyframe at that
// time. Returns the inverse edit for undo.
Result<GestureEdit> promoteInBetween(Gesture& gesture, double time, const Posture& posture);

// ---- Documents -----------------------------------------------------------------------------

inline constexpr std::string_view kGestureFormat = "signwright.gesture/1";

struct GestureJsonOptions {
  bool requireFormat = true;
  std::string pathPrefix;
  const LexiconResolver* resolver = nullptr;  // for keyframes that `use` names
};
Result<Gesture> gestureFromJson(const nlohmann::ordered_json& document,
                                const GestureJsonOptions& options = {});
Result<Gesture> parseGesture(std::string_view text, const GestureJsonOptions& options = {});
nlohmann::ordered_json gestureToJson(const Gesture& gesture, bool includeFormat = true);

}  // namespace signwright
