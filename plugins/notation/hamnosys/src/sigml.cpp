#include "signwright/notation/hamnosys/sigml.hpp"

#include "gestural_reader.hpp"
#include "signwright/notation/hamnosys/symbols.hpp"
#include "xml.hpp"

namespace signwright::hamnosys {

using xml::escape;
using xml::isSpace;
using xml::writeElement;

bool looksLikeXml(std::string_view text) {
  for (char c : text) {
    if (!isSpace(c)) return c == '<';
  }
  return false;
}

std::optional<SyntaxError> parseSigml(std::string_view text, SigmlDocument& document) {
  document = SigmlDocument{};
  xml::Node root;
  if (auto error = xml::readDocument(text, root)) return error;
  auto fail = [](std::size_t at, std::string reason) {
    return SyntaxError{at, 1, "SiGML: " + std::move(reason)};
  };
  if (root.element.name != "sigml")
    return fail(root.offset, "the root element is <" + root.element.name + ">, not <sigml>");
  for (const xml::Node& signNode : root.children) {
    if (signNode.element.name == "hamgestural_sign") {
      if (auto error = readGesturalSign(signNode, document.signs)) return error;
      continue;
    }
    if (signNode.element.name != "hns_sign") {
      return fail(signNode.offset, "<" + signNode.element.name +
                                       "> is not a sign: <sigml> holds <hns_sign> (H-SiGML) and "
                                       "<hamgestural_sign> (gestural SiGML)");
    }
    SigmlSign sign;
    for (const auto& [name, value] : signNode.element.attributes) {
      if (name == "gloss") {
        sign.gloss = value;
      } else {
        return fail(signNode.offset, "<hns_sign> has no attribute " + name);
      }
    }
    bool hasManual = false;
    for (const xml::Node& part : signNode.children) {
      if (part.element.name == "hamnosys_nonmanual") {
        if (sign.hasNonManual || hasManual) {
          return fail(part.offset, "<hamnosys_nonmanual> comes once, before <hamnosys_manual>");
        }
        sign.hasNonManual = true;
        sign.nonManual = part.element.children;
      } else if (part.element.name == "hamnosys_manual") {
        if (hasManual) return fail(part.offset, "<hamnosys_manual> comes once per sign");
        hasManual = true;
        if (!part.element.text.empty())
          return fail(part.offset, "<hamnosys_manual> holds elements, not text");
        for (const xml::Node& symbol : part.children) {
          const SymbolInfo* info = symbolByName(symbol.element.name);
          if (!info)
            return fail(symbol.offset, "<" + symbol.element.name + "> is not a HamNoSys symbol");
          if (!symbol.element.attributes.empty() || !symbol.element.children.empty() ||
              !symbol.element.text.empty()) {
            return fail(symbol.offset, "<" + symbol.element.name + "> is an empty element");
          }
          sign.manual.push_back({info->code, symbol.offset, symbol.length});
        }
      } else {
        return fail(part.offset, "<" + part.element.name + "> does not belong in <hns_sign>");
      }
    }
    if (!hasManual) return fail(signNode.offset, "<hns_sign> needs a <hamnosys_manual>");
    // The manual part must be HamNoSys that parses.
    ManualSign manual;
    if (auto error = parseTokens(sign.manual, signNode.offset + signNode.length, manual)) {
      error->reason = "SiGML sign '" + sign.gloss + "': " + error->reason;
      return error;
    }
    document.signs.push_back(std::move(sign));
  }
  if (document.signs.empty()) return fail(root.offset, "<sigml> holds no sign");
  return std::nullopt;
}

std::string writeSigml(const SigmlDocument& document) {
  std::string out = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<sigml>\n";
  for (const SigmlSign& sign : document.signs) {
    out += "  <hns_sign gloss=\"";
    escape(out, sign.gloss);
    out += "\">\n";
    if (sign.hasNonManual || !sign.nonManual.empty()) {
      XmlElement nonManual{"hamnosys_nonmanual", {}, sign.nonManual, ""};
      writeElement(out, nonManual, 2);
    }
    out += "    <hamnosys_manual>\n";
    for (const Token& token : sign.manual) {
      const SymbolInfo* info = symbolByCode(token.code);
      out += "      <";
      out += info ? std::string(info->sigmlName) : std::string("hamunknown");
      out += "/>\n";
    }
    out += "    </hamnosys_manual>\n  </hns_sign>\n";
  }
  out += "</sigml>\n";
  return out;
}

namespace {

using nlohmann::ordered_json;

ordered_json elementJson(const XmlElement& element) {
  ordered_json attributes = ordered_json::object();
  for (const auto& [name, value] : element.attributes) attributes[name] = value;
  ordered_json children = ordered_json::array();
  for (const auto& child : element.children) children.push_back(elementJson(child));
  ordered_json json{{"element", element.name}, {"attributes", attributes}};
  if (!children.empty()) json["children"] = children;
  if (!element.text.empty()) json["text"] = element.text;
  return json;
}

Result<XmlElement> elementFrom(const ordered_json& json, const std::string& path) {
  XmlElement element;
  element.name = json.at("element").get<std::string>();
  if (element.name.empty()) return Error{path + ".element: empty"};
  // Held in a variable: a range-for over items() of the temporary that value() returns would
  // iterate a destroyed object.
  const ordered_json attributes = json.value("attributes", ordered_json::object());
  for (const auto& [name, value] : attributes.items()) {
    element.attributes.emplace_back(name, value.get<std::string>());
  }
  const auto children = json.value("children", ordered_json::array());
  for (std::size_t i = 0; i < children.size(); ++i) {
    auto child = elementFrom(children[i], path + ".children[" + std::to_string(i) + "]");
    if (!child) return child.error();
    element.children.push_back(std::move(*child));
  }
  element.text = json.value("text", std::string());
  return element;
}

}  // namespace

ordered_json signToJson(const SigmlSign& sign, const ManualSign& manual) {
  ordered_json nonManual = ordered_json::array();
  for (const auto& element : sign.nonManual) nonManual.push_back(elementJson(element));
  ordered_json json{{"gloss", sign.gloss},
                    {"nonManual", sign.hasNonManual ? nonManual : ordered_json(nullptr)},
                    {"manual", manualToJson(manual)}};
  if (sign.compoundPart > 0) json["compoundPart"] = sign.compoundPart;
  if (!sign.notes.empty()) json["notes"] = sign.notes;
  return json;
}

Result<SigmlDocument> signsFromJson(const ordered_json& signs) {
  if (!signs.is_array() || signs.empty()) return Error{"signs: expected a non-empty list"};
  SigmlDocument sigml;
  for (std::size_t i = 0; i < signs.size(); ++i) {
    const std::string path = "signs[" + std::to_string(i) + "]";
    SigmlSign sign;
    sign.gloss = signs[i].value("gloss", std::string());
    const auto& symbols = signs[i].at("manual").at("symbols");
    for (std::size_t s = 0; s < symbols.size(); ++s) {
      const std::string name = symbols[s].get<std::string>();
      const SymbolInfo* info = symbolByName(name);
      if (!info) {
        return Error{path + ".manual.symbols[" + std::to_string(s) + "]: \"" + name +
                     "\" is not a HamNoSys symbol"};
      }
      sign.manual.push_back({info->code, 0, 0});
    }
    const auto nonManual = signs[i].value("nonManual", ordered_json(nullptr));
    if (!nonManual.is_null()) {
      sign.hasNonManual = true;
      for (std::size_t n = 0; n < nonManual.size(); ++n) {
        auto element = elementFrom(nonManual[n], path + ".nonManual[" + std::to_string(n) + "]");
        if (!element) return element.error();
        sign.nonManual.push_back(std::move(*element));
      }
    }
    sign.compoundPart = signs[i].value("compoundPart", 0);
    sign.notes = signs[i].value("notes", std::vector<std::string>());
    sigml.signs.push_back(std::move(sign));
  }
  return sigml;
}

}  // namespace signwright::hamnosys
