#include "gltf_builder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace signwright::exporting::gltf {

static_assert(std::endian::native == std::endian::little,
              "glTF buffers are little-endian; the builder copies values as they lie in memory");

namespace {

using ordered_json = nlohmann::ordered_json;

const char* typeName(int components) {
  switch (components) {
    case 1:
      return "SCALAR";
    case 2:
      return "VEC2";
    case 3:
      return "VEC3";
    case 4:
      return "VEC4";
    case 16:
      return "MAT4";
    default:
      throw std::invalid_argument("an accessor of " + std::to_string(components) +
                                  " components per element");
  }
}

void padTo4(std::string& bytes, char fill) {
  bytes.append((4 - bytes.size() % 4) % 4, fill);
}

void appendU32(std::string& out, std::uint32_t value) {
  char bytes[4];
  std::memcpy(bytes, &value, 4);
  out.append(bytes, 4);
}

// Min and max per component of `values` (`components` per element); zero stands in for the
// elements a sparse accessor leaves out when `includeZero`.
std::pair<ordered_json, ordered_json> bounds(std::span<const float> values, int components,
                                             bool includeZero) {
  std::vector<float> low(static_cast<std::size_t>(components),
                         includeZero ? 0.0f : std::numeric_limits<float>::infinity());
  std::vector<float> high(static_cast<std::size_t>(components),
                          includeZero ? 0.0f : -std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::size_t c = i % static_cast<std::size_t>(components);
    low[c] = std::min(low[c], values[i]);
    high[c] = std::max(high[c], values[i]);
  }
  return {ordered_json(low), ordered_json(high)};
}

std::span<const std::byte> bytesOf(std::span<const float> values) {
  return std::as_bytes(values);
}

}  // namespace

int GltfBuilder::addView(std::span<const std::byte> bytes, int target) {
  padTo4(binary_, '\0');
  ordered_json view = {{"buffer", 0}, {"byteOffset", binary_.size()}, {"byteLength", bytes.size()}};
  if (target != kNoTarget) view["target"] = target;
  binary_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  padTo4(binary_, '\0');
  views_.push_back(std::move(view));
  return static_cast<int>(views_.size()) - 1;
}

int GltfBuilder::addFloats(std::span<const float> values, int components, int target,
                           bool withBounds) {
  const char* type = typeName(components);
  const std::size_t count = values.size() / static_cast<std::size_t>(components);
  if (count == 0 || count * static_cast<std::size_t>(components) != values.size()) {
    throw std::invalid_argument("an accessor of " + std::to_string(values.size()) +
                                " floats in elements of " + std::to_string(components));
  }
  ordered_json accessor = {{"bufferView", addView(bytesOf(values), target)},
                           {"componentType", kFloat},
                           {"count", count},
                           {"type", type}};
  if (withBounds) {
    auto [low, high] = bounds(values, components, false);
    accessor["min"] = std::move(low);
    accessor["max"] = std::move(high);
  }
  accessors_.push_back(std::move(accessor));
  return static_cast<int>(accessors_.size()) - 1;
}

int GltfBuilder::addJoints(std::span<const std::uint16_t> values) {
  if (values.empty() || values.size() % 4 != 0) {
    throw std::invalid_argument("joint indices not in fours");
  }
  accessors_.push_back({{"bufferView", addView(std::as_bytes(values), kArrayBuffer)},
                        {"componentType", kUnsignedShort},
                        {"count", values.size() / 4},
                        {"type", "VEC4"}});
  return static_cast<int>(accessors_.size()) - 1;
}

std::pair<int, int> GltfBuilder::addIndexView(std::span<const std::uint32_t> indices, bool narrow,
                                              int target) {
  if (!narrow) return {addView(std::as_bytes(indices), target), kUnsignedInt};
  const std::vector<std::uint16_t> shorts(indices.begin(), indices.end());
  return {addView(std::as_bytes(std::span<const std::uint16_t>(shorts)), target), kUnsignedShort};
}

int GltfBuilder::addIndices(std::span<const std::uint32_t> indices, std::size_t vertexCount) {
  if (indices.empty()) throw std::invalid_argument("a primitive without indices");
  // An unsigned short index may not be 65535, which stands for a primitive restart.
  const auto [view, componentType] =
      addIndexView(indices, vertexCount <= 65535, kElementArrayBuffer);
  accessors_.push_back({{"bufferView", view},
                        {"componentType", componentType},
                        {"count", indices.size()},
                        {"type", "SCALAR"}});
  return static_cast<int>(accessors_.size()) - 1;
}

int GltfBuilder::addSparseVec3(std::size_t count, std::span<const std::uint32_t> indices,
                               std::span<const float> values, bool withBounds) {
  if (count == 0 || values.size() != 3 * indices.size()) {
    throw std::invalid_argument("a sparse accessor's values do not match its indices");
  }
  ordered_json accessor = {{"componentType", kFloat}, {"count", count}, {"type", "VEC3"}};
  if (!indices.empty()) {
    const auto [indexView, indexType] = addIndexView(indices, count <= 65536, kNoTarget);
    accessor["sparse"] = {{"count", indices.size()},
                          {"indices", {{"bufferView", indexView}, {"componentType", indexType}}},
                          {"values", {{"bufferView", addView(bytesOf(values), kNoTarget)}}}};
  }
  if (withBounds) {
    auto [low, high] = bounds(values, 3, indices.size() < count);
    accessor["min"] = std::move(low);
    accessor["max"] = std::move(high);
  }
  accessors_.push_back(std::move(accessor));
  return static_cast<int>(accessors_.size()) - 1;
}

ordered_json GltfBuilder::finished(const std::string* dataUri) const {
  ordered_json out = document;
  if (!binary_.empty()) {
    ordered_json buffer = {{"byteLength", binary_.size()}};
    if (dataUri) buffer["uri"] = *dataUri;
    out["buffers"] = ordered_json::array({std::move(buffer)});
    out["bufferViews"] = views_;
  }
  if (!accessors_.empty()) out["accessors"] = accessors_;
  return out;
}

std::string GltfBuilder::glb() const {
  std::string json = finished(nullptr).dump();
  padTo4(json, ' ');
  constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
  constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
  constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"
  const std::size_t total =
      12 + 8 + json.size() + (binary_.empty() ? 0 : 8 + binary_.size());  // binary_ is padded
  if (total > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("the GLB would exceed 4 GiB");
  }
  std::string out;
  out.reserve(total);
  appendU32(out, kMagic);
  appendU32(out, 2);
  appendU32(out, static_cast<std::uint32_t>(total));
  appendU32(out, static_cast<std::uint32_t>(json.size()));
  appendU32(out, kJsonChunk);
  out += json;
  if (!binary_.empty()) {
    appendU32(out, static_cast<std::uint32_t>(binary_.size()));
    appendU32(out, kBinChunk);
    out += binary_;
  }
  return out;
}

std::string GltfBuilder::embedded() const {
  const std::string uri = "data:application/octet-stream;base64," + base64(binary_);
  return finished(&uri).dump();
}

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t group =
        static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16 |
        static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8 |
        static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[group >> 18 & 63];
    out += kAlphabet[group >> 12 & 63];
    out += kAlphabet[group >> 6 & 63];
    out += kAlphabet[group & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t group = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])) << 16;
    if (rest == 2)
      group |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i + 1])) << 8;
    out += kAlphabet[group >> 18 & 63];
    out += kAlphabet[group >> 12 & 63];
    out += rest == 2 ? kAlphabet[group >> 6 & 63] : '=';
    out += '=';
  }
  return out;
}

}  // namespace signwright::exporting::gltf
