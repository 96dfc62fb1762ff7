#include "signwright/kernel/plugin/notation_system.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

#include "plugin_checks.hpp"
#include "signwright/kernel/utf8.hpp"

namespace signwright::plugin {
namespace {

Status checkText(std::string_view text) {
  if (auto bad = firstInvalidUtf8(text)) {
    return Error{"offset " + std::to_string(*bad) + ": not valid UTF-8"};
  }
  return {};
}

// The "format" of a document, or an empty string when it has none.
std::string formatOf(const nlohmann::ordered_json& document) {
  if (!document.is_object()) return {};
  const auto found = document.find("format");
  if (found == document.end() || !found->is_string()) return {};
  return found->get<std::string>();
}

Status checkSign(const nlohmann::ordered_json& sign) {
  const std::string format = formatOf(sign);
  if (format.rfind(kSignFormatPrefix, 0) != 0) {
    return Error{"format: expected a sign description (\"" + std::string(kSignFormatPrefix) +
                 "<n>\"), got " + (format.empty() ? std::string("none") : "\"" + format + "\"")};
  }
  return {};
}

// The "warnings" of a parse document as issues within the text.
void readWarnings(const nlohmann::ordered_json& document, std::string_view text,
                  std::vector<NotationIssue>& issues) {
  const auto found = document.find("warnings");
  if (found == document.end() || !found->is_array()) return;
  for (const auto& item : *found) {
    if (!item.is_object()) continue;
    const auto offset = item.find("offset");
    const auto length = item.find("length");
    const auto reason = item.find("reason");
    auto count = [](const auto& value) {
      return value->is_number_integer() && value->template get<std::int64_t>() >= 0;
    };
    if (offset == item.end() || !count(offset) || reason == item.end() || !reason->is_string()) {
      continue;
    }
    NotationIssue issue;
    issue.offset = std::min(offset->get<std::size_t>(), text.size());
    issue.length = length != item.end() && count(length)
                       ? std::min(length->get<std::size_t>(), text.size() - issue.offset)
                       : 0;
    issue.reason = reason->get<std::string>();
    issues.push_back(std::move(issue));
  }
}

}  // namespace

std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    char32_t code = 0;
    const std::size_t length = decodeUtf8(text, i, code);
    if (length == 0) return i;
    i += length;
  }
  return std::nullopt;
}

NotationInfo NotationSystem::info() const noexcept {
  return doInfo();
}

Result<nlohmann::ordered_json> NotationSystem::parse(std::string_view text) const noexcept {
  if (Status valid = checkText(text); !valid) return valid.error();
  auto document = doParse(text);
  if (!document.ok()) return document;
  const std::string expected = doInfo().documentFormat;
  const std::string format = formatOf(*document);
  if (format != expected) {
    return Error{"the notation system answered a document of format \"" + format +
                 "\"; its info says \"" + expected + "\""};
  }
  return document;
}

std::vector<NotationIssue> NotationSystem::validate(std::string_view text) const noexcept {
  if (auto bad = firstInvalidUtf8(text)) return {{*bad, 1, "not valid UTF-8"}};
  auto issues = doValidate(text);
  // Issues point into the text and come in order, whatever the plugin did.
  for (NotationIssue& issue : issues) {
    issue.offset = std::min(issue.offset, text.size());
    issue.length = std::min(issue.length, text.size() - issue.offset);
  }
  std::stable_sort(
      issues.begin(), issues.end(),
      [](const NotationIssue& a, const NotationIssue& b) { return a.offset < b.offset; });
  return issues;
}

std::vector<NotationIssue> NotationSystem::warnings(std::string_view text) const noexcept {
  std::vector<NotationIssue> issues;
  auto document = parse(text);
  if (!document.ok()) return issues;
  try {
    readWarnings(*document, text, issues);
  } catch (...) {  // a member of the wrong type is no warning
  }
  std::stable_sort(
      issues.begin(), issues.end(),
      [](const NotationIssue& a, const NotationIssue& b) { return a.offset < b.offset; });
  return issues;
}

Result<std::string> NotationSystem::format(const nlohmann::ordered_json& document) const noexcept {
  const std::string expected = doInfo().documentFormat;
  const std::string format = formatOf(document);
  if (format != expected) {
    return Error{"format: expected \"" + expected + "\", got " +
                 (format.empty() ? std::string("none") : "\"" + format + "\"")};
  }
  return doFormat(document);
}

Result<std::string> NotationSystem::transcribe(const Posture& posture) const noexcept {
  const NotationInfo about = doInfo();
  if (!about.transcribes)
    return Error{"the " + about.name + " notation system does not transcribe"};
  if (Status finite = checkFinite(posture); !finite) return finite.error();
  return doTranscribePosture(posture);
}

Result<std::string> NotationSystem::transcribe(const nlohmann::ordered_json& sign) const noexcept {
  const NotationInfo about = doInfo();
  if (!about.transcribes)
    return Error{"the " + about.name + " notation system does not transcribe"};
  if (Status valid = checkSign(sign); !valid) return valid.error();
  return doTranscribeSign(sign);
}

Result<nlohmann::ordered_json> NotationSystem::seed(std::string_view text) const noexcept {
  const NotationInfo about = doInfo();
  if (!about.seeds) return Error{"the " + about.name + " notation system does not seed signs"};
  if (Status valid = checkText(text); !valid) return valid.error();
  auto sign = doSeed(text);
  if (!sign.ok()) return sign;
  if (Status valid = checkSign(*sign); !valid) {
    return Error{"the notation system answered an invalid sign description: " +
                 valid.error().message};
  }
  return sign;
}

std::vector<NotationSymbol> NotationSystem::symbols() const noexcept {
  return doSymbols();
}

}  // namespace signwright::plugin
