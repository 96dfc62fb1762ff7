#pragma once
// The small XML reader and writer the SiGML forms share (H-SiGML in sigml.cpp, gestural SiGML in
// gestural_sigml.cpp): elements, attributes, character data, the five predefined entities and
// numeric character references, comments, processing instructions and a DOCTYPE without an
// internal subset. No external entity is ever read; elements nest at most kMaxXmlDepth deep.
// Errors give the byte offset into the text.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/notation/hamnosys/hamnosys.hpp"
#include "signwright/notation/hamnosys/sigml.hpp"

namespace signwright::hamnosys::xml {

inline constexpr int kMaxDepth = 64;

// An element as read, with where it stands in the text.
struct Node {
  XmlElement element;
  std::size_t offset = 0;  // of '<'
  std::size_t length = 0;  // up to and including the end of the element
  std::vector<Node> children;
};

// The root element of a document; the error's reason starts with "SiGML: ".
std::optional<SyntaxError> readDocument(std::string_view text, Node& root);

bool isSpace(char c);
// The value with &, <, > and " escaped.
void escape(std::string& out, std::string_view value);
// The element indented by `indent` levels of two spaces, one line per element.
void writeElement(std::string& out, const XmlElement& element, int indent);

}  // namespace signwright::hamnosys::xml
