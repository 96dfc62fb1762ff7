#pragma once
// Signs (word items) in the Movement-Hold model: a sequence of parts (holds, movements, basic
// linguistic parts, gestures, other signs, inserted and modified postures) that flattens to one
// timeline of keyframes, each remembering where it came from. See docs/formats.md, "Sign".

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/gesture.hpp"
#include "signwright/kernel/posture_reference.hpp"

namespace signwright {

inline constexpr std::string_view kSignFormat = "signwright.sign/1";

enum class SignPartKind : std::uint8_t { Hold = 1, Movement, Part, Gesture, Sign, Insert, Modify };
std::string_view signPartKindName(SignPartKind kind);  // "hold", "movement", ...

struct TimedPostureSpec {
  double time = 0.0;  // seconds from the part's start
  PostureSpec posture;
};

struct SignPart {
  SignPartKind kind = SignPartKind::Hold;
  std::string label;
  std::string role;       // Part: handShape, orientation, location, movement, nonManual
  double duration = 0.0;  // Hold
  PostureSpec posture;    // Hold, Insert
  std::vector<TimedPostureSpec> keyframes;  // Movement, Part
  std::string ref;                          // Gesture (name) or Sign (gloss)
  std::string language;                     // Sign: "" = the containing sign's language
  std::optional<Gesture> gesture;           // Gesture given inline
  double time = 0.0;                        // Insert: seconds from the sign's start
  double from = 0.0, to = 0.0;              // Modify: seconds from the sign's start
  PostureOverrides set, add;                // Modify
  // Gesture, Sign: when the part starts from another posture than the previous part ended with,
  // a transition movement of this many seconds leads into it.
  double transition = 0.25;
};

struct SignDocument {
  std::string gloss;
  std::string language;           // ISO 639-3 (ase, bfi, gsg, ...)
  bool allowsMetathesis = false;  // its segments may play in reverse order in a sentence
  std::vector<SignPart> parts;
  // Lexicon metadata carried along unchanged (notations, keywords, related, relatedSigns, note).
  nlohmann::ordered_json metadata = nlohmann::ordered_json::object();
};

struct SignJsonOptions {
  bool requireFormat = true;
  std::string pathPrefix;
};
// Structure only: names in `use` are checked when the sign is flattened with a resolver.
Result<SignDocument> signFromJson(const nlohmann::ordered_json& document,
                                  const SignJsonOptions& options = {});
Result<SignDocument> parseSign(std::string_view text, const SignJsonOptions& options = {});
nlohmann::ordered_json signToJson(const SignDocument& sign);

// ---- The flattened timeline ------------------------------------------------------------------

struct TimelineKey {
  double time = 0.0;
  Posture posture;
  std::string source;  // "LEARN parts[1] movement 'lift'"; nested signs: "WE parts[0] ... > ..."
};

enum class SegmentType : std::uint8_t { Hold = 1, Movement = 2 };

struct Segment {
  SegmentType type = SegmentType::Hold;
  std::size_t firstKey = 0, lastKey = 0;  // indices into SignTimeline::keys
  double start = 0.0, end = 0.0;
};

// What each part contributed, for `sign show`: the composition tree in document order.
struct PartSpan {
  std::string path;  // "parts[3]" or "parts[3] > parts[0]" inside a nested sign
  SignPartKind kind = SignPartKind::Hold;
  std::string label;  // label, role or reference
  double start = 0.0, end = 0.0;
  int depth = 0;
};

struct SignTimeline {
  std::string gloss;
  std::string language;
  bool allowsMetathesis = false;
  std::vector<TimelineKey> keys;
  std::vector<Segment> segments;
  std::vector<PartSpan> parts;
  double duration() const { return keys.empty() ? 0.0 : keys.back().time - keys.front().time; }
  Gesture toGesture() const;
};

// How far a sign may expand: nested signs multiply (eight signs each using the one before eight
// times flatten to 8^8 keyframes), so flattening stops at these, naming the sign and the limit.
struct FlattenOptions {
  int maxDepth = 16;             // nested signs
  std::size_t maxKeys = 10000;   // keyframes of the flattened sign
  std::size_t maxParts = 10000;  // parts of the composition tree, nested ones included
  double maxDuration = 600.0;    // seconds from the first keyframe to the last
};

// Resolves names, concatenates the parts, applies inserts and modifications and classifies the
// result into Movement-Hold segments. Every rule a part breaks is reported with its path: a hold
// whose duration is not > 0 or that starts elsewhere than the previous part ended, a movement with
// two equal adjacent postures, times that do not increase, unknown names, signs that include
// themselves.
Result<SignTimeline> flattenSign(const SignDocument& sign, const LexiconResolver* resolver,
                                 const FlattenOptions& options = {});

// Classifies consecutive keys: equal postures make a hold, runs of differing postures a movement.
std::vector<Segment> movementHoldSegments(const std::vector<TimelineKey>& keys);
// Postures equal for the Movement-Hold model (DOFs within 1e-3, fields equal).
bool samePosture(const Posture& a, const Posture& b);

}  // namespace signwright
