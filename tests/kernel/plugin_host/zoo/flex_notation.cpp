// The zoo's notation system, and the worked example of docs/plugins.md: "flex", a toy notation that
// writes how far each finger of one hand is bent. A text is up to five tokens separated by spaces,
// each a finger letter (T thumb, I index, M middle, R ring, P pinky) and a level from 0 (straight)
// to 4 (fully bent): "T0 I4 M4 R4 P4" is a fist with the thumb out. A finger left out is straight.
// Level L bends each flexion joint of the finger to L/4 of its maximum (docs/conventions.md).
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "signwright/kernel/plugin/export.hpp"
#include "signwright/kernel/posture_json.hpp"

namespace {

using nlohmann::ordered_json;
using signwright::Digit;
using signwright::Dof;
using signwright::Error;
using signwright::FingerDof;
using signwright::Posture;
using signwright::Result;
using signwright::Side;
using signwright::ThumbDof;
using signwright::plugin::NotationInfo;
using signwright::plugin::NotationIssue;
using signwright::plugin::NotationSymbol;
using signwright::plugin::PluginContext;

constexpr std::string_view kLetters = "TIMRP";
constexpr std::array<std::string_view, 5> kFingerNames{"thumb", "index", "middle", "ring", "pinky"};
constexpr int kMaxLevel = 4;
constexpr const char* kDocumentFormat = "signwright.notation.zoo-flex/1";

// The flexion DOFs a level drives, per digit (the thumb has no pip/dip: mcp and ip).
std::vector<Dof> flexionDofs(Side side, std::size_t digit) {
  if (digit == 0)
    return {signwright::thumbDof(side, ThumbDof::McpFE),
            signwright::thumbDof(side, ThumbDof::IpFE)};
  const auto finger = static_cast<Digit>(digit);
  return {signwright::fingerDof(side, finger, FingerDof::McpFE),
          signwright::fingerDof(side, finger, FingerDof::PipFE),
          signwright::fingerDof(side, finger, FingerDof::DipFE)};
}

struct Token {
  std::size_t offset = 0;
  std::string_view text;
};

std::vector<Token> tokens(std::string_view text) {
  std::vector<Token> found;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ') ++i;
    const std::size_t begin = i;
    while (i < text.size() && text[i] != ' ') ++i;
    if (i > begin) found.push_back({begin, text.substr(begin, i - begin)});
  }
  return found;
}

class FlexNotation final : public signwright::plugin::NotationSystem {
 public:
  explicit FlexNotation(Side side) : side_(side) {}

 private:
  NotationInfo doInfo() const noexcept override {
    return {"zoo-flex",      "Zoo flex", "How far each finger of one hand is bent, 0 to 4",
            kDocumentFormat, true,       true};
  }

  std::vector<NotationIssue> doValidate(std::string_view text) const noexcept override {
    std::vector<NotationIssue> issues;
    std::array<bool, 5> seen{};
    for (const Token& token : tokens(text)) {
      const std::size_t finger = kLetters.find(token.text[0]);
      if (finger == std::string_view::npos) {
        issues.push_back({token.offset, 1,
                          "'" + std::string(1, token.text[0]) + "' is not a finger (T I M R P)"});
        continue;
      }
      if (token.text.size() != 2 || token.text[1] < '0' || token.text[1] > '0' + kMaxLevel) {
        issues.push_back({token.offset + 1, token.text.size() - 1,
                          "a finger letter takes one level from 0 to 4"});
      }
      if (seen[finger]) {
        issues.push_back({token.offset, token.text.size(),
                          std::string(kFingerNames[finger]) + " appears twice"});
      }
      seen[finger] = true;
    }
    return issues;
  }

  Result<ordered_json> doParse(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("parse", [&]() -> Result<ordered_json> {
      if (auto issues = doValidate(text); !issues.empty()) {
        return Error{"offset " + std::to_string(issues.front().offset) + ": " +
                     issues.front().reason};
      }
      ordered_json fingers = ordered_json::object();
      for (std::string_view name : kFingerNames) fingers[std::string(name)] = 0;
      for (const Token& token : tokens(text)) {
        fingers[std::string(kFingerNames[kLetters.find(token.text[0])])] = token.text[1] - '0';
      }
      return ordered_json{{"format", kDocumentFormat}, {"fingers", fingers}};
    });
  }

  // Throws (nlohmann::json::type_error) on a level that is not a number; guarded() turns that into
  // an Error inside the plugin.
  Result<std::string> doFormat(const ordered_json& document) const noexcept override {
    return signwright::plugin::guarded("format", [&]() -> Result<std::string> {
      std::string text;
      const ordered_json& fingers = document.at("fingers");
      for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
        const int level = fingers.at(std::string(kFingerNames[f])).get<int>();
        if (level < 0 || level > kMaxLevel) {
          return Error{"fingers." + std::string(kFingerNames[f]) + ": " + std::to_string(level) +
                       " is outside 0..4"};
        }
        text += (text.empty() ? "" : " ") + std::string(1, kLetters[f]) + std::to_string(level);
      }
      return text;
    });
  }

  Result<std::string> doTranscribePosture(const Posture& posture) const noexcept override {
    return signwright::plugin::guarded("transcribe", [&]() -> Result<std::string> {
      std::string text;
      for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
        // The level of the finger's middle flexion joint: pip, or ip for the thumb.
        const Dof dof = flexionDofs(side_, f)[1];
        const float fraction = posture[dof] / signwright::dofInfo(dof).max;
        const int level =
            std::clamp(static_cast<int>(std::lround(fraction * kMaxLevel)), 0, kMaxLevel);
        text += (text.empty() ? "" : " ") + std::string(1, kLetters[f]) + std::to_string(level);
      }
      return text;
    });
  }

  // Transcribes the first part that holds an inline posture.
  Result<std::string> doTranscribeSign(const ordered_json& sign) const noexcept override {
    return signwright::plugin::guarded("transcribe", [&]() -> Result<std::string> {
      const auto parts = sign.find("parts");
      if (parts != sign.end() && parts->is_array()) {
        for (std::size_t p = 0; p < parts->size(); ++p) {
          const ordered_json& part = (*parts)[p];
          if (!part.is_object() || !part.contains("posture")) continue;
          signwright::PostureJsonOptions options;
          options.requireFormat = false;
          options.pathPrefix = "parts[" + std::to_string(p) + "].posture.";
          auto posture = signwright::postureFromJson(part["posture"], options);
          if (!posture.ok()) return posture.error();
          return doTranscribePosture(*posture);
        }
      }
      return Error{"parts: no part with an inline posture to transcribe"};
    });
  }

  Result<ordered_json> doSeed(std::string_view text) const noexcept override {
    return signwright::plugin::guarded("seed", [&]() -> Result<ordered_json> {
      auto document = doParse(text);
      if (!document.ok()) return document;
      Posture posture = Posture::neutral();
      for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
        const int level = (*document)["fingers"][std::string(kFingerNames[f])].get<int>();
        for (Dof dof : flexionDofs(side_, f)) {
          posture[dof] = signwright::dofInfo(dof).max * static_cast<float>(level) / kMaxLevel;
        }
      }
      signwright::PostureWriteOptions write;
      write.includeFormat = false;
      write.includeComputed = false;
      write.onlyNonDefault = true;
      ordered_json hold = {{"kind", "hold"},
                           {"duration", 0.5},
                           {"posture", signwright::postureToJson(posture, write)}};
      return ordered_json{
          {"format", "signwright.sign/1"}, {"gloss", ""}, {"parts", ordered_json::array({hold})}};
    });
  }

  std::vector<NotationSymbol> doSymbols() const noexcept override {
    std::vector<NotationSymbol> symbols;
    for (std::size_t f = 0; f < kFingerNames.size(); ++f) {
      const std::string letter(1, kLetters[f]);
      symbols.push_back({letter, letter, std::string(kFingerNames[f]), "finger",
                         "the " + std::string(kFingerNames[f])});
    }
    for (int level = 0; level <= kMaxLevel; ++level) {
      const std::string digit = std::to_string(level);
      symbols.push_back({"level" + digit, digit, "level " + digit, "level",
                         "bent " + std::to_string(level * 25) + "% of the way"});
    }
    return symbols;
  }

  Side side_;
};

// The factory: reads the "hand" configuration key (metadata default "right").
Result<std::unique_ptr<FlexNotation>> createFlexNotation(const PluginContext& context) {
  const std::string hand = context.configuration.at("hand").get<std::string>();
  if (hand != "right" && hand != "left") {
    return Error{"configuration.hand: '" + hand + "' is neither 'right' nor 'left'"};
  }
  return std::make_unique<FlexNotation>(hand == "right" ? Side::Right : Side::Left);
}

}  // namespace

SIGNWRIGHT_PLUGIN_NOTATION_SYSTEM(createFlexNotation)
