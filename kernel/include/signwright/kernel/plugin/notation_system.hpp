#pragma once
// The notation system interface: a way of writing signs down (Stokoe, HamNoSys, SignWriting, ...).
// It parses text into a structured document, validates text with the position and reason of each
// problem, formats a document back into text, transcribes a posture or a sign description into
// text, seeds a sign description from text, and describes its symbols for palettes.
//
// Structures are nlohmann::ordered_json documents, so the interface stays stable while the
// structures grow. Text is UTF-8; positions are byte offsets into it.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/plugin_interface.hpp"
#include "signwright/kernel/posture.hpp"
#include "signwright/kernel/result.hpp"

#define SIGNWRIGHT_NOTATION_SYSTEM_INTERFACE_ID "org.signwright.NotationSystem/1"

namespace signwright::plugin {

struct NotationInfo {
  std::string id;  // short and stable: "hamnosys", "stokoe", "fsw"
  std::string name;
  std::string description;
  // The "format" of the documents parse() returns and format() takes:
  // "signwright.notation.<id>/<n>".
  std::string documentFormat;
  bool transcribes = false;  // transcribe() works
  bool seeds = false;        // seed() works
};

// One problem in a text: bytes [offset, offset + length) and why.
struct NotationIssue {
  std::size_t offset = 0;
  std::size_t length = 0;
  std::string reason;
};

// A symbol for a palette.
struct NotationSymbol {
  std::string id;    // stable: "hamfist", "S14c20"
  std::string text;  // its UTF-8 text
  std::string name;
  std::string group;  // palette group ("handshape", "location", "movement", ...)
  std::string description;
};

// A sign description document ("format": "signwright.sign/<n>"): what transcribe() takes and seed()
// answers.
inline constexpr std::string_view kSignFormatPrefix = "signwright.sign/";

class NotationSystem : public PluginInterface {
 public:
  static constexpr std::string_view kInterfaceId = SIGNWRIGHT_NOTATION_SYSTEM_INTERFACE_ID;
  static constexpr PluginKind kKind = PluginKind::NotationSystem;

  NotationInfo info() const noexcept;
  // A document whose "format" is info().documentFormat. Fails on invalid UTF-8 or bad text.
  Result<nlohmann::ordered_json> parse(std::string_view text) const noexcept;
  // Every problem of the text, in order; empty when the text is valid.
  std::vector<NotationIssue> validate(std::string_view text) const noexcept;
  // What is unusual but readable in a valid text, in order: the "warnings" array of its parse()
  // document ({"offset", "length", "reason"} each), which a plugin may add; empty when the
  // document has none or the text does not parse. Not virtual: plugins built before it had
  // warnings keep working and simply have none.
  std::vector<NotationIssue> warnings(std::string_view text) const noexcept;
  // The text of a document parse() could have made.
  Result<std::string> format(const nlohmann::ordered_json& document) const noexcept;
  // The notation of a posture (its hands, mainly). Needs info().transcribes.
  Result<std::string> transcribe(const Posture& posture) const noexcept;
  // The notation of a sign description. Needs info().transcribes.
  Result<std::string> transcribe(const nlohmann::ordered_json& sign) const noexcept;
  // A sign description seeded from text, for the editor to refine. Needs info().seeds.
  Result<nlohmann::ordered_json> seed(std::string_view text) const noexcept;
  std::vector<NotationSymbol> symbols() const noexcept;

 private:
  virtual NotationInfo doInfo() const noexcept = 0;
  virtual Result<nlohmann::ordered_json> doParse(std::string_view text) const noexcept = 0;
  virtual std::vector<NotationIssue> doValidate(std::string_view text) const noexcept = 0;
  virtual Result<std::string> doFormat(const nlohmann::ordered_json& document) const noexcept = 0;
  virtual Result<std::string> doTranscribePosture(const Posture& posture) const noexcept = 0;
  virtual Result<std::string> doTranscribeSign(
      const nlohmann::ordered_json& sign) const noexcept = 0;
  virtual Result<nlohmann::ordered_json> doSeed(std::string_view text) const noexcept = 0;
  virtual std::vector<NotationSymbol> doSymbols() const noexcept = 0;
};

// Offset of the first byte that is not part of well-formed UTF-8 (overlong forms, surrogates and
// code points above U+10FFFF included), or nullopt.
std::optional<std::size_t> firstInvalidUtf8(std::string_view text);

}  // namespace signwright::plugin
