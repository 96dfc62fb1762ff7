#include "signwright/notation/hamnosys/sigml.hpp"

#include "signwright/notation/hamnosys/symbols.hpp"

namespace signwright::hamnosys {
namespace {

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}
bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
}
bool isNameChar(char c) {
  return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

// A small XML reader: elements, attributes, character data, the five predefined entities and
// numeric character references, comments, processing instructions and a DOCTYPE without an
// internal subset. Enough for SiGML; anything else is an error with its offset.
class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : text_(text) {}
  std::optional<SyntaxError> error;

  struct Node {
    XmlElement element;
    std::size_t offset = 0;  // of '<'
    std::size_t length = 0;  // up to and including the end of the element
    std::vector<Node> children;
  };

  bool readDocument(Node& root) {
    skipMisc();
    if (peek() != '<') return fail(pos_, "expected an XML element");
    if (!readElement(root, 0)) return false;
    skipMisc();
    if (pos_ < text_.size()) return fail(pos_, "unexpected content after the root element");
    return true;
  }

 private:
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  bool startsWith(std::string_view s) const { return text_.substr(pos_, s.size()) == s; }
  bool fail(std::size_t at, std::string reason) {
    error = SyntaxError{at, 1, "SiGML: " + std::move(reason)};
    return false;
  }
  void skipSpace() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) ++pos_;
  }
  // Blanks, comments, processing instructions and a DOCTYPE.
  bool skipMisc() {
    while (true) {
      skipSpace();
      if (startsWith("<!--")) {
        const std::size_t end = text_.find("-->", pos_ + 4);
        if (end == std::string_view::npos) return fail(pos_, "the comment is not closed");
        pos_ = end + 3;
      } else if (startsWith("<?")) {
        const std::size_t end = text_.find("?>", pos_ + 2);
        if (end == std::string_view::npos)
          return fail(pos_, "the processing instruction is not closed");
        pos_ = end + 2;
      } else if (startsWith("<!DOCTYPE")) {
        const std::size_t end = text_.find('>', pos_);
        if (end == std::string_view::npos ||
            text_.substr(pos_, end - pos_).find('[') != std::string_view::npos) {
          return fail(pos_, "only a DOCTYPE without an internal subset is supported");
        }
        pos_ = end + 1;
      } else {
        return true;
      }
    }
  }

  bool readName(std::string& name) {
    if (!isNameStart(peek())) return fail(pos_, "expected a name");
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && isNameChar(text_[pos_])) ++pos_;
    name.assign(text_.substr(begin, pos_ - begin));
    return true;
  }

  // Character data with references decoded, up to `stop`.
  bool readCharacters(std::string& out, char stop) {
    while (pos_ < text_.size() && text_[pos_] != stop) {
      const char c = text_[pos_];
      if (c == '<' && stop != '<') return fail(pos_, "'<' is not allowed in an attribute value");
      if (c != '&') {
        out += c;
        ++pos_;
        continue;
      }
      const std::size_t end = text_.find(';', pos_);
      if (end == std::string_view::npos || end - pos_ > 10)
        return fail(pos_, "malformed entity reference");
      const std::string_view entity = text_.substr(pos_ + 1, end - pos_ - 1);
      if (entity == "amp")
        out += '&';
      else if (entity == "lt")
        out += '<';
      else if (entity == "gt")
        out += '>';
      else if (entity == "quot")
        out += '"';
      else if (entity == "apos")
        out += '\'';
      else if (entity.size() > 1 && entity[0] == '#') {
        unsigned long value = 0;
        const bool hex = entity[1] == 'x';
        const std::string_view digits = entity.substr(hex ? 2 : 1);
        if (digits.empty()) return fail(pos_, "malformed character reference");
        for (char d : digits) {
          int v = -1;
          if (d >= '0' && d <= '9')
            v = d - '0';
          else if (hex && d >= 'a' && d <= 'f')
            v = d - 'a' + 10;
          else if (hex && d >= 'A' && d <= 'F')
            v = d - 'A' + 10;
          if (v < 0) return fail(pos_, "malformed character reference");
          value = value * (hex ? 16u : 10u) + static_cast<unsigned long>(v);
          if (value > 0x10FFFF) return fail(pos_, "character reference beyond U+10FFFF");
        }
        if (value == 0 || (value >= 0xD800 && value <= 0xDFFF)) {
          return fail(pos_, "character reference to an invalid code point");
        }
        appendUtf8(out, static_cast<char32_t>(value));
      } else {
        return fail(pos_, "unknown entity &" + std::string(entity) + ";");
      }
      pos_ = end + 1;
    }
    return true;
  }

  bool readElement(Node& node, int depth) {
    if (depth > 64) return fail(pos_, "elements nested too deeply");
    node.offset = pos_;
    ++pos_;  // '<'
    if (!readName(node.element.name)) return false;
    while (true) {
      const std::size_t before = pos_;
      skipSpace();
      if (peek() == '/' && peek(1) == '>') {
        pos_ += 2;
        node.length = pos_ - node.offset;
        return true;
      }
      if (peek() == '>') {
        ++pos_;
        break;
      }
      if (pos_ == before) return fail(pos_, "expected an attribute, '>' or '/>'");
      std::pair<std::string, std::string> attribute;
      if (!readName(attribute.first)) return false;
      skipSpace();
      if (peek() != '=') return fail(pos_, "expected '=' after the attribute name");
      ++pos_;
      skipSpace();
      const char quote = peek();
      if (quote != '"' && quote != '\'') return fail(pos_, "expected a quoted attribute value");
      ++pos_;
      if (!readCharacters(attribute.second, quote)) return false;
      if (peek() != quote) return fail(pos_, "the attribute value is not closed");
      ++pos_;
      for (const auto& existing : node.element.attributes) {
        if (existing.first == attribute.first)
          return fail(pos_, "attribute " + attribute.first + " appears twice");
      }
      node.element.attributes.push_back(std::move(attribute));
    }
    // Content.
    std::string text;
    while (true) {
      if (pos_ >= text_.size()) {
        return fail(node.offset, "<" + node.element.name + "> is not closed");
      }
      if (startsWith("</")) {
        pos_ += 2;
        std::string name;
        const std::size_t at = pos_;
        if (!readName(name)) return false;
        if (name != node.element.name) {
          return fail(at, "</" + name + "> closes <" + node.element.name + ">");
        }
        skipSpace();
        if (peek() != '>') return fail(pos_, "expected '>'");
        ++pos_;
        node.length = pos_ - node.offset;
        break;
      }
      if (startsWith("<!--") || startsWith("<?")) {
        if (!skipMisc()) return false;
        continue;
      }
      if (startsWith("<![CDATA[")) {
        const std::size_t end = text_.find("]]>", pos_);
        if (end == std::string_view::npos) return fail(pos_, "CDATA is not closed");
        text.append(text_.substr(pos_ + 9, end - pos_ - 9));
        pos_ = end + 3;
        continue;
      }
      if (peek() == '<') {
        Node child;
        if (!readElement(child, depth + 1)) return false;
        node.element.children.push_back(child.element);
        node.children.push_back(std::move(child));
        continue;
      }
      if (!readCharacters(text, '<')) return false;
    }
    std::size_t first = 0;
    while (first < text.size() && isSpace(text[first])) ++first;
    std::size_t last = text.size();
    while (last > first && isSpace(text[last - 1])) --last;
    node.element.text = text.substr(first, last - first);
    return true;
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

void escape(std::string& out, std::string_view value) {
  for (char c : value) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
}

void writeElement(std::string& out, const XmlElement& element, int indent) {
  out.append(static_cast<std::size_t>(indent) * 2, ' ');
  out += '<';
  out += element.name;
  for (const auto& [name, value] : element.attributes) {
    out += ' ';
    out += name;
    out += "=\"";
    escape(out, value);
    out += '"';
  }
  if (element.children.empty() && element.text.empty()) {
    out += "/>\n";
    return;
  }
  out += '>';
  if (element.children.empty()) {
    escape(out, element.text);
  } else {
    out += '\n';
    if (!element.text.empty()) {
      out.append(static_cast<std::size_t>(indent + 1) * 2, ' ');
      escape(out, element.text);
      out += '\n';
    }
    for (const XmlElement& child : element.children) writeElement(out, child, indent + 1);
    out.append(static_cast<std::size_t>(indent) * 2, ' ');
  }
  out += "</";
  out += element.name;
  out += ">\n";
}

}  // namespace

bool looksLikeXml(std::string_view text) {
  for (char c : text) {
    if (!isSpace(c)) return c == '<';
  }
  return false;
}

std::optional<SyntaxError> parseSigml(std::string_view text, SigmlDocument& document) {
  document = SigmlDocument{};
  XmlReader reader(text);
  XmlReader::Node root;
  if (!reader.readDocument(root)) return reader.error;
  auto fail = [](std::size_t at, std::string reason) {
    return SyntaxError{at, 1, "SiGML: " + std::move(reason)};
  };
  if (root.element.name != "sigml")
    return fail(root.offset, "the root element is <" + root.element.name + ">, not <sigml>");
  for (const XmlReader::Node& signNode : root.children) {
    if (signNode.element.name != "hns_sign") {
      return fail(signNode.offset, "<" + signNode.element.name +
                                       "> is not supported: only H-SiGML signs (<hns_sign>)");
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
    for (const XmlReader::Node& part : signNode.children) {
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
        for (const XmlReader::Node& symbol : part.children) {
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
  if (document.signs.empty()) return fail(root.offset, "<sigml> holds no <hns_sign>");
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
  return {{"gloss", sign.gloss},
          {"nonManual", sign.hasNonManual ? nonManual : ordered_json(nullptr)},
          {"manual", manualToJson(manual)}};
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
    sigml.signs.push_back(std::move(sign));
  }
  return sigml;
}

}  // namespace signwright::hamnosys
