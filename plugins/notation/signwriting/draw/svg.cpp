// A drawing as a self-contained SVG document: the glyphs' outlines are written as path data, so
// the picture needs no font where it is shown.
#include <cmath>
#include <cstdio>

#include "sutton_faces.hpp"

namespace signwright::signwriting {
namespace {

void appendNumber(std::string& out, double value) {
  char buffer[32];
  int n = std::snprintf(buffer, sizeof buffer, "%.3f", value);
  while (n > 0 && buffer[n - 1] == '0') --n;
  if (n > 0 && buffer[n - 1] == '.') --n;
  out.append(buffer, static_cast<std::size_t>(n));
}

void appendPaint(std::string& out, const char* attribute, Rgba colour) {
  out += ' ';
  out += attribute;
  out += "=\"" + colourText(colour) + '"';
  if (colour.a != 0 && colour.a != 255) {
    out += ' ';
    out += attribute;
    out += "-opacity=\"";
    appendNumber(out, colour.a / 255.0);
    out += '"';
  }
}

void appendRect(std::string& out, double x, double y, double w, double h, Rgba colour) {
  out += "  <rect x=\"";
  appendNumber(out, x);
  out += "\" y=\"";
  appendNumber(out, y);
  out += "\" width=\"";
  appendNumber(out, w);
  out += "\" height=\"";
  appendNumber(out, h);
  out += '"';
  appendPaint(out, "fill", colour);
  out += "/>\n";
}

}  // namespace

std::string drawingSvg(const Drawing& drawing, const SuttonFonts& fonts, double scale) {
  SuttonFonts::Faces& faces = fonts.faces();
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\" width=\"";
  appendNumber(out, std::ceil(drawing.width * scale));
  out += "\" height=\"";
  appendNumber(out, std::ceil(drawing.height * scale));
  out += "\" viewBox=\"";
  appendNumber(out, drawing.left);
  out += ' ';
  appendNumber(out, drawing.top);
  out += ' ';
  appendNumber(out, std::ceil(drawing.width * scale) / scale);
  out += ' ';
  appendNumber(out, std::ceil(drawing.height * scale) / scale);
  out += "\">\n";
  if (drawing.background) {
    appendRect(out, drawing.left, drawing.top, drawing.width, drawing.height, *drawing.background);
  }
  for (const BackgroundBox& box : drawing.boxes) {
    appendRect(out, box.x, box.y, box.width, box.height, box.colour);
  }
  for (const PlacedSymbol& symbol : drawing.symbols) {
    out += "  <g class=\"symbol\" data-key=\"" + keyText(symbol.key) + "\" transform=\"translate(";
    appendNumber(out, symbol.x);
    out += ' ';
    appendNumber(out, symbol.y);
    out += ')';
    if (symbol.zoom != 1.0) {
      out += " scale(";
      appendNumber(out, symbol.zoom);
      out += ')';
    }
    out += "\">\n";
    for (GlyphLayer layer : {GlyphLayer::Fill, GlyphLayer::Line}) {
      const std::string& data = faces.pathData(symbol.key, layer);
      if (data.empty()) continue;
      out += layer == GlyphLayer::Fill ? "    <path class=\"fill\"" : "    <path class=\"line\"";
      appendPaint(out, "fill", layer == GlyphLayer::Fill ? symbol.fill : symbol.line);
      out += " d=\"" + data + "\"/>\n";
    }
    out += "  </g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace signwright::signwriting
