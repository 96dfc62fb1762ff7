#include "xml.hpp"

#include "signwright/notation/hamnosys/symbols.hpp"

namespace signwright::hamnosys::xml {
namespace {

bool isNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
}
bool isNameChar(char c) {
  return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

class XmlReader {
 public:
  explicit XmlReader(std::string_view text) : text_(text) {}
  std::optional<SyntaxError> error;

  bool readDocument(Node& root) {
    if (!skipMisc()) return false;
    if (peek() != '<') return fail(pos_, "expected an XML element");
    if (!readElement(root, 0)) return false;
    if (!skipMisc()) return false;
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
    if (depth > kMaxDepth) {
      return fail(pos_, "elements nested too deeply at offset " + std::to_string(pos_) +
                            " (more than " + std::to_string(kMaxDepth) + " levels)");
    }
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

}  // namespace

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

std::optional<SyntaxError> readDocument(std::string_view text, Node& root) {
  XmlReader reader(text);
  if (!reader.readDocument(root)) return reader.error;
  return std::nullopt;
}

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

}  // namespace signwright::hamnosys::xml
