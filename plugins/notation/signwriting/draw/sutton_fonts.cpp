// Opening the Sutton SignWriting fonts with FreeType and reading their glyphs.
#include <ft2build.h>
#include FT_OUTLINE_H

#include <cmath>
#include <cstdio>
#include <system_error>

#include "sutton_faces.hpp"

namespace signwright::signwriting {
namespace {

// Outline decomposition into SVG path commands, in FSW units with y pointing down.
struct PathWriter {
  std::string* out = nullptr;
  double k = 1.0;
  bool open = false;

  void number(double value) {
    char buffer[32];
    // Two decimals are a hundredth of an FSW unit: far below a pixel at any useful scale.
    int n = std::snprintf(buffer, sizeof buffer, "%.2f", value);
    while (n > 0 && buffer[n - 1] == '0') --n;
    if (n > 0 && buffer[n - 1] == '.') --n;
    if (n == 2 && buffer[0] == '-' && buffer[1] == '0') {
      buffer[0] = '0';
      n = 1;
    }
    out->append(buffer, static_cast<std::size_t>(n));
  }
  void point(const FT_Vector* p) {
    number(static_cast<double>(p->x) * k);
    *out += ' ';
    number(-static_cast<double>(p->y) * k);
  }
  void command(char c) {
    if (!out->empty()) *out += ' ';
    *out += c;
  }
};

int moveTo(const FT_Vector* to, void* user) {
  auto* w = static_cast<PathWriter*>(user);
  if (w->open) w->command('Z');
  w->command('M');
  w->point(to);
  w->open = true;
  return 0;
}
int lineTo(const FT_Vector* to, void* user) {
  auto* w = static_cast<PathWriter*>(user);
  w->command('L');
  w->point(to);
  return 0;
}
int conicTo(const FT_Vector* control, const FT_Vector* to, void* user) {
  auto* w = static_cast<PathWriter*>(user);
  w->command('Q');
  w->point(control);
  *w->out += ' ';
  w->point(to);
  return 0;
}
int cubicTo(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
  auto* w = static_cast<PathWriter*>(user);
  w->command('C');
  w->point(c1);
  *w->out += ' ';
  w->point(c2);
  *w->out += ' ';
  w->point(to);
  return 0;
}

Result<FT_Face> openFace(FT_Library library, const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    return Error{file.string() +
                 ": no such font file (the Sutton SignWriting fonts, npm "
                 "@sutton-signwriting/font-ttf, are installed by the build)"};
  }
  FT_Face face = nullptr;
  if (FT_New_Face(library, file.c_str(), 0, &face) != 0 || face == nullptr) {
    return Error{file.string() + ": FreeType cannot read this font"};
  }
  if (FT_Select_Charmap(face, FT_ENCODING_UNICODE) != 0 || !FT_IS_SCALABLE(face)) {
    FT_Done_Face(face);
    return Error{file.string() + ": not a scalable font with a Unicode character map"};
  }
  return face;
}

}  // namespace

SuttonFonts::Faces::~Faces() {
  if (fill != nullptr) FT_Done_Face(fill);
  if (line != nullptr) FT_Done_Face(line);
  if (library != nullptr) FT_Done_FreeType(library);
}

FT_UInt SuttonFonts::Faces::glyphIndex(SymbolKey key, GlyphLayer layer) const {
  if (key.isNull()) return 0;
  const char32_t base = layer == GlyphLayer::Line ? kLineGlyphBase : kFillGlyphBase;
  return FT_Get_Char_Index(face(layer), static_cast<FT_ULong>(base + key.id()));
}

double SuttonFonts::Faces::unitsPerFontUnit(GlyphLayer layer) const {
  return kGlyphFontSize / static_cast<double>(face(layer)->units_per_EM);
}

const std::string& SuttonFonts::Faces::pathData(SymbolKey key, GlyphLayer layer) {
  const std::uint32_t slot =
      static_cast<std::uint32_t>(key.id()) * 2u + (layer == GlyphLayer::Line ? 1u : 0u);
  if (auto found = paths.find(slot); found != paths.end()) return found->second;
  std::string& data = paths[slot];
  const FT_UInt index = glyphIndex(key, layer);
  FT_Face f = face(layer);
  if (index == 0 ||
      FT_Load_Glyph(f, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
      f->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
    return data;
  }
  PathWriter writer{&data, unitsPerFontUnit(layer), false};
  FT_Outline_Funcs funcs{};
  funcs.move_to = moveTo;
  funcs.line_to = lineTo;
  funcs.conic_to = conicTo;
  funcs.cubic_to = cubicTo;
  FT_Outline_Decompose(&f->glyph->outline, &funcs, &writer);
  if (writer.open) writer.command('Z');
  return data;
}

SuttonFonts::SuttonFonts(std::unique_ptr<Faces> faces) : faces_(std::move(faces)) {}
SuttonFonts::SuttonFonts(SuttonFonts&&) noexcept = default;
SuttonFonts& SuttonFonts::operator=(SuttonFonts&&) noexcept = default;
SuttonFonts::~SuttonFonts() = default;

Result<SuttonFonts> SuttonFonts::open(const std::filesystem::path& folder) {
  auto faces = std::make_unique<Faces>();
  faces->folder = folder;
  if (FT_Init_FreeType(&faces->library) != 0) return Error{"FreeType cannot start"};
  auto line = openFace(faces->library, folder / kLineFontFile);
  if (!line) return line.error();
  faces->line = *line;
  auto fill = openFace(faces->library, folder / kFillFontFile);
  if (!fill) return fill.error();
  faces->fill = *fill;
  return SuttonFonts(std::move(faces));
}

const std::filesystem::path& SuttonFonts::folder() const {
  return faces_->folder;
}

bool SuttonFonts::hasLineGlyph(SymbolKey key) const {
  return faces_->glyphIndex(key, GlyphLayer::Line) != 0;
}

bool SuttonFonts::hasFillGlyph(SymbolKey key) const {
  return faces_->glyphIndex(key, GlyphLayer::Fill) != 0;
}

std::optional<std::array<int, 2>> SuttonFonts::symbolSize(SymbolKey key) const {
  const FT_UInt index = faces_->glyphIndex(key, GlyphLayer::Line);
  if (index == 0) return std::nullopt;
  FT_Face f = faces_->line;
  if (FT_Load_Glyph(f, index, FT_LOAD_NO_SCALE | FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP) != 0 ||
      f->glyph->format != FT_GLYPH_FORMAT_OUTLINE) {
    return std::nullopt;
  }
  FT_BBox box;
  FT_Outline_Get_CBox(&f->glyph->outline, &box);
  const double k = faces_->unitsPerFontUnit(GlyphLayer::Line);
  // The ink from the origin (top left) to its right and bottom edges; a hair's margin so that
  // outlines ending exactly on a unit do not round up.
  return std::array<int, 2>{static_cast<int>(std::ceil(static_cast<double>(box.xMax) * k - 1e-3)),
                            static_cast<int>(std::ceil(-static_cast<double>(box.yMin) * k - 1e-3))};
}

Result<std::filesystem::path> findSuttonFonts(
    const std::optional<std::filesystem::path>& given,
    const std::vector<std::filesystem::path>& pluginDirectories) {
  std::vector<std::filesystem::path> candidates;
  if (given) {
    candidates.push_back(*given);
  } else {
    for (const auto& directory : pluginDirectories)
      candidates.push_back(directory / "sw_notation_signwriting" / "fonts");
  }
  std::string looked;
  for (const auto& folder : candidates) {
    std::error_code error;
    if (std::filesystem::is_regular_file(folder / kLineFontFile, error)) return folder;
    looked += (looked.empty() ? "" : ", ") + (folder / kLineFontFile).string();
  }
  if (looked.empty()) looked = "nothing (no plugin directory)";
  return Error{std::string("the Sutton SignWriting fonts were not found: looked for ") + looked};
}

}  // namespace signwright::signwriting
