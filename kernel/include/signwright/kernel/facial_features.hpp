#pragma once
// What the posture's feature codes mean. head.rEyeID and head.lEyeID each describe one eye and its
// brow as 10 x brow + lid; head.mouthID describes the mouth as 100 x cheeks + 10 x opening + lips.
// Body models give each component its shape (the generated avatar's face_rig.json); editors offer
// the components by name. A code whose digits fall outside these tables is a body model's own
// (kept as it is, shown as a number).
//
// Components, digit by digit:
//   brow     0 neutral, 1 raised (yes/no questions), 2 furrowed (wh-questions)
//   lid      0 open, 1 wide, 2 squint, 3 closed
//   lips     0 neutral, 1 rounded ("oo"), 2 stretched, 3 pressed ("mm")
//   opening  0 closed, 1 half open, 2 wide open ("cha")
//   cheeks   0 neutral, 1 puffed

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace signwright {

enum class Brow : std::uint8_t { Neutral = 0, Raised, Furrowed };
enum class Lid : std::uint8_t { Open = 0, Wide, Squint, Closed };
enum class Lips : std::uint8_t { Neutral = 0, Rounded, Stretched, Pressed };
enum class MouthOpening : std::uint8_t { Closed = 0, Half, Wide };
enum class Cheeks : std::uint8_t { Neutral = 0, Puffed };

inline constexpr std::array<std::string_view, 3> kBrowNames{"neutral", "raised", "furrowed"};
inline constexpr std::array<std::string_view, 4> kLidNames{"open", "wide", "squint", "closed"};
inline constexpr std::array<std::string_view, 4> kLipsNames{"neutral", "rounded", "stretched",
                                                            "pressed"};
inline constexpr std::array<std::string_view, 3> kOpeningNames{"closed", "half open", "wide open"};
inline constexpr std::array<std::string_view, 2> kCheeksNames{"neutral", "puffed"};

struct EyeFeature {
  Brow brow = Brow::Neutral;
  Lid lid = Lid::Open;
  bool operator==(const EyeFeature&) const = default;
};

struct MouthFeature {
  Lips lips = Lips::Neutral;
  MouthOpening opening = MouthOpening::Closed;
  Cheeks cheeks = Cheeks::Neutral;
  bool operator==(const MouthFeature&) const = default;
};

// The components of an eye code; nullopt when the code is not 10 x brow + lid with known digits.
std::optional<EyeFeature> decodeEyeFeature(std::int64_t code);
std::int64_t encodeEyeFeature(EyeFeature feature);

// The components of a mouth code; nullopt when it is not 100 x cheeks + 10 x opening + lips.
std::optional<MouthFeature> decodeMouthFeature(std::int64_t code);
std::int64_t encodeMouthFeature(MouthFeature feature);

}  // namespace signwright
