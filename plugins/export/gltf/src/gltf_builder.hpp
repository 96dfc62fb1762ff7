#pragma once
// A glTF 2.0 asset assembled in memory: the JSON document and the one binary buffer its accessors
// read, written as binary glTF (.glb: a 12-byte header, a JSON chunk padded with spaces, a BIN
// chunk padded with zeros) or as glTF JSON with the buffer embedded as a base64 data URI (.gltf).
// The layout follows the Khronos glTF 2.0 specification: every buffer view starts on a 4-byte
// boundary, vertex attributes are tightly packed (no byteStride), POSITION accessors and
// animation inputs carry min and max.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

namespace signwright::exporting::gltf {

// Buffer view targets (glTF: the GL buffer a view is meant for); animation, skin and sparse data
// have none.
inline constexpr int kNoTarget = 0;
inline constexpr int kArrayBuffer = 34962;         // vertex attributes
inline constexpr int kElementArrayBuffer = 34963;  // triangle indices

// Accessor component types (glTF takes GL's enum values).
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;

class GltfBuilder {
 public:
  // The document without buffers, bufferViews and accessors, which the builder adds when the
  // asset is finished. Callers fill asset, scenes, nodes, meshes, skins, animations.
  nlohmann::ordered_json document = nlohmann::ordered_json::object();

  // Accessors; each answers its index. Throw std::invalid_argument on inconsistent sizes.
  // `values` holds count x components floats (1, 2, 3, 4 or 16); with `withBounds`, min and max
  // per component (POSITION and animation inputs need them).
  int addFloats(std::span<const float> values, int components, int target, bool withBounds);
  // VEC4 joint indices of a skinned primitive, as unsigned shorts.
  int addJoints(std::span<const std::uint16_t> values);
  // Triangle indices, as unsigned shorts when `vertexCount` allows, else unsigned ints.
  int addIndices(std::span<const std::uint32_t> indices, std::size_t vertexCount);
  // A VEC3 float accessor of `count` elements, zero except at `indices` (strictly increasing),
  // which take `values` (3 per index). Without indices the accessor is all zeros (no buffer
  // view). Bounds cover every element, the zeros included.
  int addSparseVec3(std::size_t count, std::span<const std::uint32_t> indices,
                    std::span<const float> values, bool withBounds);

  // The finished asset.
  std::string glb() const;       // binary glTF
  std::string embedded() const;  // glTF JSON, the buffer as a base64 data URI

 private:
  int addView(std::span<const std::byte> bytes, int target);
  // A view of indices as unsigned shorts (`narrow`) or ints; answers the view and the component
  // type.
  std::pair<int, int> addIndexView(std::span<const std::uint32_t> indices, bool narrow, int target);
  // The document with its buffer (`dataUri` as its uri, or none for GLB), views and accessors.
  nlohmann::ordered_json finished(const std::string* dataUri) const;

  std::string binary_;  // the buffer, a multiple of 4 bytes long
  nlohmann::ordered_json views_ = nlohmann::ordered_json::array();
  nlohmann::ordered_json accessors_ = nlohmann::ordered_json::array();
};

// RFC 4648 base64 with padding.
std::string base64(std::string_view bytes);

}  // namespace signwright::exporting::gltf
