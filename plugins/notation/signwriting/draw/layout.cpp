// Where each symbol of a sign text goes, and in which colours.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "signwright/notation/signwriting/drawing.hpp"

namespace signwright::signwriting {
namespace {

struct NamedColour {
  std::string_view name;
  Rgba colour;
};

// The 16 basic colour keywords of CSS (CSS Color Module Level 3, 4.1) and orange (CSS 2.1).
constexpr NamedColour kNamedColours[] = {
    {"black", {0, 0, 0, 255}},       {"silver", {192, 192, 192, 255}},
    {"gray", {128, 128, 128, 255}},  {"grey", {128, 128, 128, 255}},
    {"white", {255, 255, 255, 255}}, {"maroon", {128, 0, 0, 255}},
    {"red", {255, 0, 0, 255}},       {"purple", {128, 0, 128, 255}},
    {"fuchsia", {255, 0, 255, 255}}, {"magenta", {255, 0, 255, 255}},
    {"green", {0, 128, 0, 255}},     {"lime", {0, 255, 0, 255}},
    {"olive", {128, 128, 0, 255}},   {"yellow", {255, 255, 0, 255}},
    {"navy", {0, 0, 128, 255}},      {"blue", {0, 0, 255, 255}},
    {"teal", {0, 128, 128, 255}},    {"aqua", {0, 255, 255, 255}},
    {"cyan", {0, 255, 255, 255}},    {"orange", {255, 165, 0, 255}},
    {"transparent", {0, 0, 0, 0}},
};

// A sign's or punctuation's extent before it is placed: FSW coordinates.
struct ItemBox {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  double zoom = 1.0;
  int lane = 0;  // -1 left, 0 middle, +1 right (box markers L, M/B, R)
};

double zoomOf(const std::optional<Style>& style) {
  if (!style || style->zoom.empty() || style->zoom == "x") return 1.0;
  const double zoom = std::strtod(style->zoom.c_str(), nullptr);
  return zoom > 0.0 && std::isfinite(zoom) ? zoom : 1.0;
}

Result<Rgba> styleColour(const std::string& text, std::size_t item, const char* what) {
  if (auto colour = parseColour(text)) return *colour;
  return Error{"item " + std::to_string(item + 1) + ": " + what + " colour '" + text +
               "' is not a colour this drawing knows (3 or 6 hex digits, or a basic CSS name)"};
}

struct ItemStyle {
  Rgba line, fill;
  std::optional<Rgba> background;
  bool colorize = false;
  std::vector<std::optional<Rgba>> symbolLine, symbolFill;  // by 0-based symbol index
};

Result<ItemStyle> resolveStyle(const std::optional<Style>& style, std::size_t symbols,
                               std::size_t item, const DrawOptions& options) {
  ItemStyle out{options.line, options.fill, std::nullopt, false, {}, {}};
  out.symbolLine.resize(symbols);
  out.symbolFill.resize(symbols);
  if (!style) return out;
  out.colorize = style->colorize;
  if (!style->background.empty()) {
    auto colour = styleColour(style->background, item, "background");
    if (!colour) return colour.error();
    out.background = *colour;
  }
  if (style->detail) {
    auto line = styleColour(style->detail->line, item, "line");
    if (!line) return line.error();
    out.line = *line;
    // A line colour given on its own is the colour of the line only (the fill stays).
    if (!style->detail->fill.empty()) {
      auto fill = styleColour(style->detail->fill, item, "fill");
      if (!fill) return fill.error();
      out.fill = *fill;
    }
  }
  for (const SymbolStyle& symbol : style->symbols) {
    if (symbol.index < 1 || static_cast<std::size_t>(symbol.index) > symbols) continue;
    const auto at = static_cast<std::size_t>(symbol.index - 1);
    auto line = styleColour(symbol.colors.line, item, "line");
    if (!line) return line.error();
    out.symbolLine[at] = *line;
    if (!symbol.colors.fill.empty()) {
      auto fill = styleColour(symbol.colors.fill, item, "fill");
      if (!fill) return fill.error();
      out.symbolFill[at] = *fill;
    }
  }
  return out;
}

Status checkGlyph(const SuttonFonts& fonts, SymbolKey key, std::size_t item) {
  if (fonts.hasLineGlyph(key)) return {};
  return Error{"item " + std::to_string(item + 1) + ": " +
               (fonts.folder() / kLineFontFile).string() + " has no glyph for " + keyText(key)};
}

}  // namespace

std::optional<Rgba> parseColour(std::string_view text) {
  if (!text.empty() && text.front() == '#') text.remove_prefix(1);
  const bool hex =
      (text.size() == 3 || text.size() == 6) &&
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isxdigit(c) != 0; });
  if (hex) {
    // #rgb is #rrggbb with each digit doubled.
    const std::size_t digits = text.size() / 3;
    auto channel = [&](std::size_t i) {
      unsigned value = 0;
      std::from_chars(text.data() + i * digits, text.data() + (i + 1) * digits, value, 16);
      return static_cast<std::uint8_t>(digits == 1 ? value * 17 : value);
    };
    return Rgba{channel(0), channel(1), channel(2), 255};
  }
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const NamedColour& named : kNamedColours) {
    if (named.name == lower) return named.colour;
  }
  return std::nullopt;
}

std::string colourText(Rgba colour) {
  if (colour.a == 0) return "none";
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "#";
  for (std::uint8_t channel : {colour.r, colour.g, colour.b}) {
    out += kHex[channel >> 4];
    out += kHex[channel & 0xF];
  }
  return out;
}

Rgba categoryColour(SymbolCategory category) {
  switch (category) {
    case SymbolCategory::Hand:
      return {0x00, 0x00, 0xCC, 255};
    case SymbolCategory::Movement:
      return {0xCC, 0x00, 0x00, 255};
    case SymbolCategory::Dynamics:
      return {0xFF, 0x00, 0x99, 255};
    case SymbolCategory::Head:
      return {0x00, 0x66, 0x00, 255};
    case SymbolCategory::Body:
      return {0x00, 0x00, 0x00, 255};
    case SymbolCategory::Location:
      return {0x88, 0x44, 0x11, 255};
    case SymbolCategory::Punctuation:
      return {0xFF, 0x99, 0x00, 255};
  }
  return {0, 0, 0, 255};
}

Result<Drawing> layoutText(const SignText& text, const SuttonFonts& fonts,
                           const DrawOptions& options) {
  Drawing drawing;
  drawing.items = text.items.size();
  drawing.background = options.background;
  const bool single = text.items.size() == 1 && std::holds_alternative<Sign>(text.items[0]);

  // Each item's box in its own FSW coordinates (with its style's padding).
  std::vector<ItemBox> boxes;
  std::vector<ItemStyle> styles;
  for (std::size_t i = 0; i < text.items.size(); ++i) {
    ItemBox box;
    const std::optional<Style>* style = nullptr;
    std::size_t count = 0;
    if (const auto* sign = std::get_if<Sign>(&text.items[i])) {
      style = &sign->style;
      count = sign->symbols.size();
      box.x1 = box.y1 = std::numeric_limits<double>::max();
      for (const SpatialSymbol& symbol : sign->symbols) {
        if (Status ok = checkGlyph(fonts, symbol.key, i); !ok) return ok.error();
        box.x1 = std::min<double>(box.x1, symbol.coord.x);
        box.y1 = std::min<double>(box.y1, symbol.coord.y);
      }
      if (sign->symbols.empty()) box.x1 = box.y1 = 500;
      box.x2 = std::max<double>(box.x1, sign->max.x);
      box.y2 = std::max<double>(box.y1, sign->max.y);
      box.lane = sign->box == BoxMarker::Left ? -1 : sign->box == BoxMarker::Right ? 1 : 0;
    } else {
      const auto& punctuation = std::get<Punctuation>(text.items[i]);
      if (Status ok = checkGlyph(fonts, punctuation.key, i); !ok) return ok.error();
      style = &punctuation.style;
      count = 1;
      const auto size = fonts.symbolSize(punctuation.key).value_or(std::array<int, 2>{0, 0});
      box.x1 = punctuation.coord.x;
      box.y1 = punctuation.coord.y;
      box.x2 = box.x1 + size[0];
      box.y2 = box.y1 + size[1];
    }
    box.zoom = zoomOf(*style);
    if (*style && (*style)->padding) {
      const double pad = *(*style)->padding;
      box.x1 -= pad;
      box.y1 -= pad;
      box.x2 += pad;
      box.y2 += pad;
    }
    auto resolved = resolveStyle(*style, count, i, options);
    if (!resolved) return resolved.error();
    boxes.push_back(box);
    styles.push_back(std::move(*resolved));
  }

  // Where each item's FSW point (ax, ay) lands: (ox, oy). A single sign keeps its coordinates;
  // in a column the signs' x = 500 lines up (plus the lane), in a row their y = 500.
  const double pad = options.padding;
  std::vector<std::array<double, 4>> anchors;  // ax, ay, ox, oy
  double left = 0, top = 0, right = 0, bottom = 0;
  if (single) {
    const ItemBox& box = boxes[0];
    anchors.push_back({box.x1, box.y1, box.x1, box.y1});
    left = box.x1 - pad;
    top = box.y1 - pad;
    right = box.x1 + (box.x2 - box.x1) * box.zoom + pad;
    bottom = box.y1 + (box.y2 - box.y1) * box.zoom + pad;
  } else {
    const bool column = options.direction == TextDirection::Column;
    // The extent across the direction of writing, relative to the centre line.
    double cursor = pad, lowCross = std::numeric_limits<double>::max(),
           highCross = std::numeric_limits<double>::lowest();
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const ItemBox& box = boxes[i];
      if (i > 0) cursor += options.spacing;
      if (column) {
        const double centre = 50.0 * box.lane;
        anchors.push_back({500, box.y1, centre, cursor});
        lowCross = std::min(lowCross, centre + (box.x1 - 500) * box.zoom);
        highCross = std::max(highCross, centre + (box.x2 - 500) * box.zoom);
        cursor += (box.y2 - box.y1) * box.zoom;
      } else {
        anchors.push_back({box.x1, 500, cursor, 0});
        lowCross = std::min(lowCross, (box.y1 - 500) * box.zoom);
        highCross = std::max(highCross, (box.y2 - 500) * box.zoom);
        cursor += (box.x2 - box.x1) * box.zoom;
      }
    }
    if (boxes.empty()) lowCross = highCross = 0;
    // Move the centre line so that the widest item starts at the padding.
    const double shift = pad - lowCross;
    for (auto& anchor : anchors) (column ? anchor[2] : anchor[3]) += shift;
    const double along = cursor + pad, across = highCross - lowCross + 2 * pad;
    right = column ? across : along;
    bottom = column ? along : across;
  }
  drawing.left = left;
  drawing.top = top;
  drawing.width = std::max(1.0, right - left);
  drawing.height = std::max(1.0, bottom - top);

  auto place = [&](std::size_t i, double x, double y) {
    const auto& a = anchors[i];
    return std::array<double, 2>{a[2] + (x - a[0]) * boxes[i].zoom,
                                 a[3] + (y - a[1]) * boxes[i].zoom};
  };
  for (std::size_t i = 0; i < text.items.size(); ++i) {
    const ItemStyle& style = styles[i];
    if (style.background) {
      const auto corner = place(i, boxes[i].x1, boxes[i].y1);
      drawing.boxes.push_back({corner[0], corner[1], (boxes[i].x2 - boxes[i].x1) * boxes[i].zoom,
                               (boxes[i].y2 - boxes[i].y1) * boxes[i].zoom, *style.background});
    }
    auto add = [&](SymbolKey key, Coordinate coord, std::size_t index) {
      const auto at = place(i, coord.x, coord.y);
      Rgba line = style.line;
      if (style.symbolLine[index])
        line = *style.symbolLine[index];
      else if (style.colorize)
        line = categoryColour(categoryOf(key));
      const Rgba fill = style.symbolFill[index].value_or(style.fill);
      drawing.symbols.push_back({key, at[0], at[1], boxes[i].zoom, line, fill, i});
    };
    if (const auto* sign = std::get_if<Sign>(&text.items[i])) {
      for (std::size_t s = 0; s < sign->symbols.size(); ++s)
        add(sign->symbols[s].key, sign->symbols[s].coord, s);
    } else {
      const auto& punctuation = std::get<Punctuation>(text.items[i]);
      add(punctuation.key, punctuation.coord, 0);
    }
  }
  return drawing;
}

}  // namespace signwright::signwriting
