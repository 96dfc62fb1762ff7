#include "signwright/kernel/facial_features.hpp"

namespace signwright {

std::optional<EyeFeature> decodeEyeFeature(std::int64_t code) {
  if (code < 0 || code >= 100) return std::nullopt;
  const auto brow = static_cast<std::size_t>(code / 10), lid = static_cast<std::size_t>(code % 10);
  if (brow >= kBrowNames.size() || lid >= kLidNames.size()) return std::nullopt;
  return EyeFeature{static_cast<Brow>(brow), static_cast<Lid>(lid)};
}

std::int64_t encodeEyeFeature(EyeFeature feature) {
  return 10 * static_cast<std::int64_t>(feature.brow) + static_cast<std::int64_t>(feature.lid);
}

std::optional<MouthFeature> decodeMouthFeature(std::int64_t code) {
  if (code < 0 || code >= 1000) return std::nullopt;
  const auto cheeks = static_cast<std::size_t>(code / 100);
  const auto opening = static_cast<std::size_t>((code / 10) % 10);
  const auto lips = static_cast<std::size_t>(code % 10);
  if (cheeks >= kCheeksNames.size() || opening >= kOpeningNames.size() ||
      lips >= kLipsNames.size()) {
    return std::nullopt;
  }
  return MouthFeature{static_cast<Lips>(lips), static_cast<MouthOpening>(opening),
                      static_cast<Cheeks>(cheeks)};
}

std::int64_t encodeMouthFeature(MouthFeature feature) {
  return 100 * static_cast<std::int64_t>(feature.cheeks) +
         10 * static_cast<std::int64_t>(feature.opening) + static_cast<std::int64_t>(feature.lips);
}

}  // namespace signwright
