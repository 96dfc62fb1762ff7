#pragma once
// A declarative description of a HID glove's input report ("signwright.hidglove/1"), so that a
// user adds a glove without writing code: which bytes hold which sensor, how to scale them, which
// hand it is. docs/devices.md documents the file; devices/data/hid_gloves/ holds examples.
//
//   {
//     "format": "signwright.hidglove/1",
//     "name": "Example flex glove",
//     "vendorId": "0x1209", "productId": "0x0001",   (hex strings or numbers)
//     "hand": "right",
//     "reportId": 1,             (optional: the first byte of each report must be this number)
//     "reportSize": 12,          (bytes, including the report id byte when there is one)
//     "sampleRate": 100,         (optional, Hz)
//     "channels": [
//       {"name": "index.flexion", "offset": 1, "type": "u16le", "min": 0, "max": 4095},
//       {"name": "index-middle.abduction", "offset": 9, "type": "u8", "bits": [0, 4], "min": 0,
//       "max": 15}
//     ]
//   }
//
// A channel's value is (raw - min) / (max - min): a fraction of the sensor's range, as every
// Signwright glove driver reports it. Channel names follow channel_meaning.hpp without the hand
// prefix, which the map's "hand" supplies. "bits": [first, count] takes a bit field of the value.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/dof.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::devices {

inline constexpr std::string_view kHidGloveFormat = "signwright.hidglove/1";

enum class HidFieldType : std::uint8_t {
  U8 = 1,
  I8,
  U16LE,
  U16BE,
  I16LE,
  I16BE,
  U32LE,
  U32BE,
  F32LE
};
std::size_t hidFieldSize(HidFieldType type);

struct HidReportField {
  std::string channel;  // with the hand prefix: "rHand.index.flexion"
  std::size_t offset = 0;
  HidFieldType type = HidFieldType::U8;
  std::uint8_t bitOffset = 0;
  std::uint8_t bitCount = 0;  // 0: the whole value
  double min = 0.0;           // raw value at fraction 0
  double max = 1.0;           // raw value at fraction 1
};

struct HidReportMap {
  std::string name;
  std::uint16_t vendorId = 0;
  std::uint16_t productId = 0;
  Side side = Side::Right;
  std::optional<std::uint8_t> reportId;
  std::size_t reportSize = 0;
  double sampleRate = 0.0;
  std::vector<HidReportField> fields;

  std::vector<std::string> channels() const;
};

// Every problem on its own line, naming its JSON path: "channels[2].offset: 14 + 2 bytes of u16le
// do not fit in a report of 12 bytes".
Result<HidReportMap> parseHidReportMap(std::string_view json);

// NotANumber: a float field holds NaN or an infinity, which is no reading (the report is dropped,
// as a foreign or damaged one is).
enum class HidReportStatus : std::uint8_t {
  Ok = 1,
  WrongReportId = 2,
  TooShort = 3,
  NotANumber = 4
};

// Decodes a report into one value per field (fractions of each sensor's range).
HidReportStatus decodeHidReport(const HidReportMap& map, std::span<const std::uint8_t> report,
                                std::span<float> values);
// Writes a report from fractions (simulators): the inverse of decodeHidReport.
void encodeHidReport(const HidReportMap& map, std::span<const float> values,
                     std::span<std::uint8_t> report);

}  // namespace signwright::devices
