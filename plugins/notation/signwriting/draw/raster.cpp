// A drawing in pixels: FreeType renders each glyph (anti-aliased coverage) at the symbol's exact
// sub-pixel position, and the coverage is composited "source over" in the layer's colour.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

#include "sutton_faces.hpp"

namespace signwright::signwriting {
namespace {

// Source-over of `colour` at `coverage` (0..255) onto a straight-alpha pixel.
void blend(std::uint8_t* pixel, Rgba colour, unsigned coverage) {
  const double source = coverage / 255.0 * (colour.a / 255.0);
  if (source <= 0.0) return;
  const double destination = pixel[3] / 255.0;
  const double alpha = source + destination * (1.0 - source);
  const std::uint8_t channels[3] = {colour.r, colour.g, colour.b};
  for (int c = 0; c < 3; ++c) {
    const double value = (channels[c] * source + pixel[c] * destination * (1.0 - source)) / alpha;
    pixel[c] = static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 255.0)));
  }
  pixel[3] = static_cast<std::uint8_t>(std::lround(alpha * 255.0));
}

void fillRect(RgbaPicture& picture, double x, double y, double w, double h, Rgba colour) {
  const int x0 = std::max(0, static_cast<int>(std::lround(x)));
  const int y0 = std::max(0, static_cast<int>(std::lround(y)));
  const int x1 = std::min(picture.width, static_cast<int>(std::lround(x + w)));
  const int y1 = std::min(picture.height, static_cast<int>(std::lround(y + h)));
  for (int row = y0; row < y1; ++row) {
    for (int column = x0; column < x1; ++column) {
      blend(&picture.rgba[(static_cast<std::size_t>(row) * picture.width + column) * 4], colour,
            255);
    }
  }
}

// Renders one glyph with its origin at pixel position (x, y) (y down).
void drawGlyph(RgbaPicture& picture, SuttonFonts::Faces& faces, SymbolKey key, GlyphLayer layer,
               double x, double y, double pixelsPerUnit, Rgba colour) {
  if (colour.a == 0) return;
  const FT_UInt index = faces.glyphIndex(key, layer);
  if (index == 0) return;
  FT_Face face = faces.face(layer);
  FT_F26Dot6& current = layer == GlyphLayer::Line ? faces.lineSize : faces.fillSize;
  const auto size = static_cast<FT_F26Dot6>(std::lround(kGlyphFontSize * pixelsPerUnit * 64.0));
  if (size != current) {
    if (FT_Set_Char_Size(face, 0, size, 72, 72) != 0) return;
    current = size;
  }
  const double originX = std::floor(x), originY = std::floor(y);
  FT_Vector delta{static_cast<FT_Pos>(std::lround((x - originX) * 64.0)),
                  static_cast<FT_Pos>(-std::lround((y - originY) * 64.0))};
  FT_Set_Transform(face, nullptr, &delta);
  const bool loaded =
      FT_Load_Glyph(face, index, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP | FT_LOAD_RENDER) == 0;
  FT_Set_Transform(face, nullptr, nullptr);
  if (!loaded) return;
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& bitmap = slot->bitmap;
  if (bitmap.pixel_mode != FT_PIXEL_MODE_GRAY) return;
  const int left = static_cast<int>(originX) + slot->bitmap_left;
  const int top = static_cast<int>(originY) - slot->bitmap_top;
  for (unsigned row = 0; row < bitmap.rows; ++row) {
    const int py = top + static_cast<int>(row);
    if (py < 0 || py >= picture.height) continue;
    const unsigned char* source = bitmap.buffer + static_cast<std::ptrdiff_t>(row) * bitmap.pitch;
    for (unsigned column = 0; column < bitmap.width; ++column) {
      const int px = left + static_cast<int>(column);
      if (px < 0 || px >= picture.width || source[column] == 0) continue;
      blend(&picture.rgba[(static_cast<std::size_t>(py) * picture.width + px) * 4], colour,
            source[column]);
    }
  }
}

void writeToVector(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
  out->insert(out->end(), data, data + length);
}

void flushNothing(png_structp) {}

}  // namespace

Rgba RgbaPicture::at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return {0, 0, 0, 0};
  const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  return {p[0], p[1], p[2], p[3]};
}

RgbaPicture rasterise(const Drawing& drawing, const SuttonFonts& fonts, double scale) {
  RgbaPicture picture;
  picture.width = std::max(1, static_cast<int>(std::ceil(drawing.width * scale - 1e-9)));
  picture.height = std::max(1, static_cast<int>(std::ceil(drawing.height * scale - 1e-9)));
  picture.rgba.assign(static_cast<std::size_t>(picture.width) * picture.height * 4, 0);
  auto px = [&](double x) { return (x - drawing.left) * scale; };
  auto py = [&](double y) { return (y - drawing.top) * scale; };
  if (drawing.background) {
    fillRect(picture, 0, 0, picture.width, picture.height, *drawing.background);
  }
  for (const BackgroundBox& box : drawing.boxes) {
    fillRect(picture, px(box.x), py(box.y), box.width * scale, box.height * scale, box.colour);
  }
  SuttonFonts::Faces& faces = fonts.faces();
  for (const PlacedSymbol& symbol : drawing.symbols) {
    const double ppu = scale * symbol.zoom;
    drawGlyph(picture, faces, symbol.key, GlyphLayer::Fill, px(symbol.x), py(symbol.y), ppu,
              symbol.fill);
    drawGlyph(picture, faces, symbol.key, GlyphLayer::Line, px(symbol.x), py(symbol.y), ppu,
              symbol.line);
  }
  return picture;
}

Result<std::vector<std::uint8_t>> encodePng(int width, int height, const std::uint8_t* rgba) {
  std::vector<std::uint8_t> out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return Error{"cannot start the PNG encoder"};
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(rgba + static_cast<std::size_t>(y) * width * 4);
  }
  // libpng reports errors by longjmp; nothing between here and the end needs unwinding.
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return Error{"encoding the PNG failed"};
  }
  png_set_write_fn(png, &out, writeToVector, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  // A faster level than zlib's default 6: sign pictures are mostly flat colour and small.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Status writePngFile(const std::filesystem::path& path, int width, int height,
                    const std::uint8_t* rgba) {
  auto bytes = encodePng(width, height, rgba);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return Error{path.string() + ": cannot write (" + std::strerror(errno) + ")"};
  file.write(reinterpret_cast<const char*>(bytes->data()),
             static_cast<std::streamsize>(bytes->size()));
  file.close();
  if (!file) return Error{path.string() + ": writing failed"};
  return {};
}

}  // namespace signwright::signwriting
