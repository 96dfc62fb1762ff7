#pragma once
// Postures in gesture and sign documents are either inline or built from named lexicon entries:
// {"posture": NAME, "rHandShape": NAME, "lHandShape": NAME, "facial": NAME, "set": {PATH: value}}.
// The kernel knows no database: a LexiconResolver (implemented by the lexicon) answers names.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/json_reader.hpp"  // appendProblem
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright {

struct Gesture;
struct SignDocument;

// Values set on top of a posture: continuous DOFs and integer fields.
struct PostureOverrides {
  std::vector<std::pair<Dof, float>> dofs;
  std::vector<std::pair<Field, std::int64_t>> fields;
  void applyTo(Posture& posture) const;
  bool empty() const { return dofs.empty() && fields.empty(); }
};

// Answers the names used in documents. Every method returns nullopt for an unknown name.
class LexiconResolver {
 public:
  virtual ~LexiconResolver() = default;
  virtual std::optional<Posture> posture(std::string_view name) const = 0;
  virtual std::optional<HandConfiguration> handConfiguration(std::string_view name) const = 0;
  // The thumb contacts the named hand configuration declares (0: none, or an unknown name). A
  // posture built from the shape carries them, and the hand constraint solver keeps them.
  // Pure, so that no resolver (a wrapper of another one included) drops them by default.
  virtual ThumbContacts handContacts(std::string_view name) const = 0;
  // A facial signal as the head DOFs and fields it sets (expression, degree, features).
  virtual std::optional<PostureOverrides> facialSignal(std::string_view name) const = 0;
  virtual std::optional<Gesture> gesture(std::string_view name) const = 0;
  // A sign by gloss in a sign language (ISO 639-3 code).
  virtual std::optional<SignDocument> sign(std::string_view gloss,
                                           std::string_view language) const = 0;
};

struct PostureSpec {
  std::optional<Posture> inlinePosture;  // "posture": {...}
  std::string postureName;               // use.posture ("" = neutral)
  std::string rHandShape, lHandShape, facial;
  PostureOverrides set;  // use.set
  bool usesNames() const { return !inlinePosture; }
};

// Reads a keyframe-like object holding either "posture" (inline) or "use" (names). `path` prefixes
// messages ("parts[1].keyframes[0]"). Problems are appended to `problems`, one per line.
std::optional<PostureSpec> readPostureSpec(const nlohmann::ordered_json& object,
                                           const std::string& path, std::string& problems);
// Reads {"PATH": value, ...} into overrides; paths are DOF or field paths (center[1] for arrays).
PostureOverrides readOverrides(const nlohmann::ordered_json& object, const std::string& path,
                               std::string& problems);
nlohmann::ordered_json overridesToJson(const PostureOverrides& overrides);
nlohmann::ordered_json postureSpecToJson(const PostureSpec& spec);

// Builds the posture a spec describes; names go through `resolver` (may be null when the spec is
// inline). The error names `path` and the unknown entry.
Result<Posture> resolvePosture(const PostureSpec& spec, const LexiconResolver* resolver,
                               const std::string& path);

}  // namespace signwright
