// Median cut over a clip's colour histogram, and Floyd-Steinberg dithering to the palette.
#include "signwright/export_video/gif_palette.hpp"

#include <algorithm>
#include <limits>

namespace signwright::export_video {
namespace {

constexpr int kCellBits = 5;
constexpr int kCellsPerAxis = 1 << kCellBits;
constexpr int kCellCount = kCellsPerAxis * kCellsPerAxis * kCellsPerAxis;
constexpr int kCellSize = 256 / kCellsPerAxis;
constexpr int kCacheBits = 16;
constexpr std::size_t kCacheSize = std::size_t{1} << kCacheBits;

// The cache slot of colour 0xRRGGBB (Fibonacci hashing).
std::size_t cacheSlot(std::uint32_t colour) {
  return static_cast<std::size_t>((colour * 2654435761u) >> (32 - kCacheBits));
}

int cellOf(int r, int g, int b) {
  return ((r >> 3) << (2 * kCellBits)) | ((g >> 3) << kCellBits) | (b >> 3);
}

int squaredDistance(const Rgb& c, int r, int g, int b) {
  const int dr = c[0] - r, dg = c[1] - g, db = c[2] - b;
  return dr * dr + dg * dg + db * db;
}

struct Entry {
  std::array<int, 3> cell;  // 5-bit coordinates
  std::uint64_t count = 0;
  std::array<std::uint64_t, 3> sum{};
};

struct Box {
  std::size_t begin = 0, end = 0;  // entries
  std::uint64_t count = 0;
  int axis = 0;   // the longest side
  int range = 0;  // its length in cells
};

Box measured(const std::vector<Entry>& entries, std::size_t begin, std::size_t end) {
  Box box;
  box.begin = begin;
  box.end = end;
  std::array<int, 3> low{kCellsPerAxis, kCellsPerAxis, kCellsPerAxis}, high{-1, -1, -1};
  for (std::size_t i = begin; i < end; ++i) {
    box.count += entries[i].count;
    for (int a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], entries[i].cell[a]);
      high[a] = std::max(high[a], entries[i].cell[a]);
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (high[a] - low[a] > box.range) {
      box.range = high[a] - low[a];
      box.axis = a;
    }
  }
  return box;
}

std::uint8_t roundedMean(std::uint64_t sum, std::uint64_t count) {
  return static_cast<std::uint8_t>(std::min<std::uint64_t>(255, (sum + count / 2) / count));
}

}  // namespace

ColourHistogram::ColourHistogram() : cells_(kCellCount) {}

void ColourHistogram::add(std::span<const std::uint8_t> rgb) {
  for (std::size_t i = 0; i + 2 < rgb.size(); i += 3) {
    Cell& cell = cells_[static_cast<std::size_t>(cellOf(rgb[i], rgb[i + 1], rgb[i + 2]))];
    ++cell.count;
    cell.sum[0] += rgb[i];
    cell.sum[1] += rgb[i + 1];
    cell.sum[2] += rgb[i + 2];
  }
}

std::vector<Rgb> ColourHistogram::medianCut(std::size_t colours) const {
  std::vector<Entry> entries;
  for (int index = 0; index < kCellCount; ++index) {
    const Cell& cell = cells_[static_cast<std::size_t>(index)];
    if (cell.count == 0) continue;
    Entry entry;
    entry.cell = {index >> (2 * kCellBits), (index >> kCellBits) & (kCellsPerAxis - 1),
                  index & (kCellsPerAxis - 1)};
    entry.count = cell.count;
    entry.sum = cell.sum;
    entries.push_back(entry);
  }
  if (entries.empty()) return {Rgb{0, 0, 0}};
  colours = std::max<std::size_t>(colours, 1);

  std::vector<Box> boxes{measured(entries, 0, entries.size())};
  while (boxes.size() < colours) {
    // The box with the most pixels times the longest side, among those of more than one cell.
    std::size_t chosen = boxes.size();
    double best = 0.0;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].end - boxes[b].begin < 2) continue;
      const double priority = static_cast<double>(boxes[b].count) * (boxes[b].range + 1);
      if (chosen == boxes.size() || priority > best) {
        chosen = b;
        best = priority;
      }
    }
    if (chosen == boxes.size()) break;
    const Box box = boxes[chosen];
    const auto first = entries.begin() + static_cast<std::ptrdiff_t>(box.begin);
    const auto last = entries.begin() + static_cast<std::ptrdiff_t>(box.end);
    std::sort(first, last, [axis = box.axis](const Entry& a, const Entry& b) {
      return a.cell[axis] != b.cell[axis] ? a.cell[axis] < b.cell[axis] : a.count > b.count;
    });
    // The weighted median, leaving at least one entry on each side.
    std::uint64_t seen = 0;
    std::size_t split = box.begin + 1;
    for (std::size_t i = box.begin; i + 1 < box.end; ++i) {
      seen += entries[i].count;
      split = i + 1;
      if (2 * seen >= box.count) break;
    }
    boxes[chosen] = measured(entries, box.begin, split);
    boxes.push_back(measured(entries, split, box.end));
  }

  std::vector<Rgb> palette;
  for (const Box& box : boxes) {
    std::array<std::uint64_t, 3> sum{};
    for (std::size_t i = box.begin; i < box.end; ++i) {
      for (int a = 0; a < 3; ++a) sum[a] += entries[i].sum[a];
    }
    palette.push_back(Rgb{roundedMean(sum[0], box.count), roundedMean(sum[1], box.count),
                          roundedMean(sum[2], box.count)});
  }
  return palette;
}

PaletteMapper::PaletteMapper(std::vector<Rgb> palette)
    : palette_(std::move(palette)),
      candidateStart_(kCellCount, std::numeric_limits<std::uint32_t>::max()),
      candidateCount_(kCellCount, 0),
      cacheKeys_(kCacheSize, kNoColour),
      cacheIndices_(kCacheSize, 0) {
  if (palette_.empty()) palette_.push_back(Rgb{0, 0, 0});
  if (palette_.size() > 256) palette_.resize(256);
}

std::span<const std::uint8_t> PaletteMapper::candidates(int cell) {
  const auto c = static_cast<std::size_t>(cell);
  if (candidateStart_[c] == std::numeric_limits<std::uint32_t>::max()) {
    // An entry can be the nearest to some colour of the cell only if its nearest distance to the
    // cell is within the smallest farthest distance of any entry.
    const std::array<int, 3> low{(cell >> (2 * kCellBits)) * kCellSize,
                                 ((cell >> kCellBits) & (kCellsPerAxis - 1)) * kCellSize,
                                 (cell & (kCellsPerAxis - 1)) * kCellSize};
    std::vector<int> nearDistance(palette_.size());
    int bound = std::numeric_limits<int>::max();
    for (std::size_t p = 0; p < palette_.size(); ++p) {
      int nearSum = 0, farSum = 0;
      for (int a = 0; a < 3; ++a) {
        const int v = palette_[p][static_cast<std::size_t>(a)];
        const int lo = low[static_cast<std::size_t>(a)], hi = lo + kCellSize - 1;
        const int near = v < lo ? lo - v : (v > hi ? v - hi : 0);
        const int far = std::max(v - lo, hi - v);
        nearSum += near * near;
        farSum += far * far;
      }
      nearDistance[p] = nearSum;
      bound = std::min(bound, farSum);
    }
    candidateStart_[c] = static_cast<std::uint32_t>(candidateList_.size());
    for (std::size_t p = 0; p < palette_.size(); ++p) {
      if (nearDistance[p] <= bound) candidateList_.push_back(static_cast<std::uint8_t>(p));
    }
    candidateCount_[c] = static_cast<std::uint16_t>(candidateList_.size() - candidateStart_[c]);
  }
  return {candidateList_.data() + candidateStart_[c], candidateCount_[c]};
}

std::uint8_t PaletteMapper::nearest(int r, int g, int b) {
  const auto colour = static_cast<std::uint32_t>((r << 16) | (g << 8) | b);
  const std::size_t slot = cacheSlot(colour);
  if (cacheKeys_[slot] == colour) return cacheIndices_[slot];
  std::uint8_t best = 0;
  int bestDistance = std::numeric_limits<int>::max();
  for (std::uint8_t p : candidates(cellOf(r, g, b))) {
    const int d = squaredDistance(palette_[p], r, g, b);
    if (d < bestDistance) {
      bestDistance = d;
      best = p;
    }
  }
  cacheKeys_[slot] = colour;
  cacheIndices_[slot] = best;
  return best;
}

int PaletteMapper::distance(std::uint8_t index, int r, int g, int b) const {
  return squaredDistance(palette_[index], r, g, b);
}

void PaletteMapper::dither(std::span<const std::uint8_t> rgb, int width, int height,
                           std::span<std::uint8_t> indices, int cleanDistance) {
  // Two rows of errors (in sixteenths), one pixel of margin each side; rows alternate direction.
  const auto w = static_cast<std::size_t>(width);
  const std::size_t rowLength = (w + 2) * 3;
  errors_.assign(2 * rowLength, 0);
  for (int y = 0; y < height; ++y) {
    int* current = errors_.data() + (y % 2) * static_cast<std::ptrdiff_t>(rowLength);
    int* next = errors_.data() + ((y + 1) % 2) * static_cast<std::ptrdiff_t>(rowLength);
    std::fill(next, next + rowLength, 0);
    const bool forward = y % 2 == 0;
    const int step = forward ? 1 : -1;
    for (int i = 0; i < width; ++i) {
      const int x = forward ? i : width - 1 - i;
      const std::size_t pixel = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
      const std::size_t e = static_cast<std::size_t>(x + 1) * 3;
      const std::uint8_t* source = rgb.data() + pixel * 3;
      if (cleanDistance > 0) {
        const std::uint8_t own = nearest(source[0], source[1], source[2]);
        if (distance(own, source[0], source[1], source[2]) <= cleanDistance) {
          indices[pixel] = own;  // the error that reached it is dropped
          continue;
        }
      }
      std::array<int, 3> value{};
      for (std::size_t a = 0; a < 3; ++a) {
        const int v = source[a] + (current[e + a] + (current[e + a] >= 0 ? 8 : -8)) / 16;
        value[a] = std::clamp(v, 0, 255);
      }
      const std::uint8_t index = nearest(value[0], value[1], value[2]);
      indices[pixel] = index;
      for (std::size_t a = 0; a < 3; ++a) {
        const int error = value[a] - palette_[index][a];
        const auto ahead = static_cast<std::size_t>(static_cast<int>(e) + step * 3) + a;
        const auto behind = static_cast<std::size_t>(static_cast<int>(e) - step * 3) + a;
        current[ahead] += error * 7;
        next[behind] += error * 3;
        next[e + a] += error * 5;
        next[ahead] += error;
      }
    }
  }
}

}  // namespace signwright::export_video
