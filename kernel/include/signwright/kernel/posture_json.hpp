#pragma once
// The posture document, "signwright.posture/1". Missing fields take their neutral default; an
// unknown field, a wrong type or a value outside its declared range is an error naming the JSON
// path ("rHand.index.pipFE: 170 is outside [-12, 101]"). Computed fields (elbowCenter, palmCenter,
// palmOrientation, palmDirection) are written on output and ignored on input.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright {

inline constexpr std::string_view kPostureFormat = "signwright.posture/1";

struct PostureJsonOptions {
  bool requireFormat = true;  // false for postures embedded in larger documents
  // Prefix for error paths when the posture sits inside another document ("keyframes[2].posture.").
  std::string pathPrefix;
};

// Every problem is reported, one line per problem, in Error::message.
Result<Posture> postureFromJson(const nlohmann::ordered_json& document,
                                const PostureJsonOptions& options = {});
Result<Posture> parsePosture(std::string_view text, const PostureJsonOptions& options = {});

struct PostureWriteOptions {
  bool includeFormat = true;
  bool includeComputed = true;  // requires posture.computed.valid
  bool onlyNonDefault = false;  // omit DOFs and fields that equal their default
};
nlohmann::ordered_json postureToJson(const Posture& posture,
                                     const PostureWriteOptions& options = {});

// A hand's thumb contacts as documents write them (a hand configuration's "contacts", a posture's
// "contacts": {"rHand": [...]}): a list of {"thumb": "tip", "finger": "index", "at": "tip"}, one
// per finger whose tip the thumb tip touches. "thumb" and "at" name the parts in contact and may
// only be "tip" (the default); "finger" is index, middle, ring or pinky. Problems are appended to
// `problems` (one per line, each starting with `path`).
ThumbContacts readThumbContacts(const nlohmann::ordered_json& list, const std::string& path,
                                std::string& problems);
nlohmann::ordered_json thumbContactsToJson(ThumbContacts contacts);

}  // namespace signwright
