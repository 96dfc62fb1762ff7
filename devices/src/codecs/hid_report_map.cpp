#include "signwright/devices/codecs/hid_report_map.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "signwright/kernel/json_reader.hpp"

namespace signwright::devices {

namespace {

using Json = nlohmann::ordered_json;

struct TypeName {
  std::string_view name;
  HidFieldType type;
};
constexpr TypeName kTypes[] = {
    {"u8", HidFieldType::U8},       {"i8", HidFieldType::I8},       {"u16le", HidFieldType::U16LE},
    {"u16be", HidFieldType::U16BE}, {"i16le", HidFieldType::I16LE}, {"i16be", HidFieldType::I16BE},
    {"u32le", HidFieldType::U32LE}, {"u32be", HidFieldType::U32BE}, {"f32le", HidFieldType::F32LE}};

bool isSigned(HidFieldType type) {
  return type == HidFieldType::I8 || type == HidFieldType::I16LE || type == HidFieldType::I16BE;
}

std::uint32_t readUnsigned(std::span<const std::uint8_t> report, std::size_t offset,
                           HidFieldType type) {
  const std::uint8_t* p = report.data() + offset;
  switch (type) {
    case HidFieldType::U8:
    case HidFieldType::I8:
      return p[0];
    case HidFieldType::U16LE:
    case HidFieldType::I16LE:
      return static_cast<std::uint32_t>(p[0] | p[1] << 8);
    case HidFieldType::U16BE:
    case HidFieldType::I16BE:
      return static_cast<std::uint32_t>(p[0] << 8 | p[1]);
    case HidFieldType::U32LE:
    case HidFieldType::F32LE:
      return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
             static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
    case HidFieldType::U32BE:
      return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
             static_cast<std::uint32_t>(p[2]) << 8 | static_cast<std::uint32_t>(p[3]);
  }
  return 0;
}

void writeUnsigned(std::span<std::uint8_t> report, std::size_t offset, HidFieldType type,
                   std::uint32_t value) {
  std::uint8_t* p = report.data() + offset;
  switch (type) {
    case HidFieldType::U8:
    case HidFieldType::I8:
      p[0] = static_cast<std::uint8_t>(value);
      break;
    case HidFieldType::U16LE:
    case HidFieldType::I16LE:
      p[0] = static_cast<std::uint8_t>(value);
      p[1] = static_cast<std::uint8_t>(value >> 8);
      break;
    case HidFieldType::U16BE:
    case HidFieldType::I16BE:
      p[0] = static_cast<std::uint8_t>(value >> 8);
      p[1] = static_cast<std::uint8_t>(value);
      break;
    case HidFieldType::U32LE:
    case HidFieldType::F32LE:
      for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(value >> (8 * i));
      break;
    case HidFieldType::U32BE:
      for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(value >> (8 * (3 - i)));
      break;
  }
}

// The raw value of a field as a number (sign, bit field and float applied).
double rawValue(const HidReportField& field, std::span<const std::uint8_t> report) {
  const std::uint32_t bits = readUnsigned(report, field.offset, field.type);
  if (field.type == HidFieldType::F32LE) {
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
  }
  if (field.bitCount > 0) {
    const std::uint32_t mask = field.bitCount >= 32 ? 0xFFFFFFFFu : (1u << field.bitCount) - 1u;
    return static_cast<double>((bits >> field.bitOffset) & mask);
  }
  if (isSigned(field.type)) {
    const std::size_t size = hidFieldSize(field.type);
    const std::uint32_t signBit = 1u << (8 * size - 1);
    const auto extended = static_cast<std::int64_t>(bits) -
                          ((bits & signBit) != 0 ? (std::int64_t{1} << (8 * size)) : 0);
    return static_cast<double>(extended);
  }
  return static_cast<double>(bits);
}

// The range of values a field can hold (the default min/max).
std::pair<double, double> fieldRange(HidFieldType type, std::uint8_t bitCount) {
  if (bitCount > 0) return {0.0, std::ldexp(1.0, bitCount) - 1.0};
  switch (type) {
    case HidFieldType::U8:
      return {0, 255};
    case HidFieldType::I8:
      return {-128, 127};
    case HidFieldType::U16LE:
    case HidFieldType::U16BE:
      return {0, 65535};
    case HidFieldType::I16LE:
    case HidFieldType::I16BE:
      return {-32768, 32767};
    case HidFieldType::U32LE:
    case HidFieldType::U32BE:
      return {0, 4294967295.0};
    case HidFieldType::F32LE:
      return {0, 1};
  }
  return {0, 1};
}

std::optional<std::uint32_t> unsignedValue(const Json& value, std::uint32_t limit) {
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v <= limit) return static_cast<std::uint32_t>(v);
    return std::nullopt;
  }
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    char* end = nullptr;
    const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    const unsigned long parsed = std::strtoul(text.c_str(), &end, hex ? 16 : 10);
    if (text.empty() || end != text.c_str() + text.size() || parsed > limit) return std::nullopt;
    return static_cast<std::uint32_t>(parsed);
  }
  return std::nullopt;
}

}  // namespace

std::size_t hidFieldSize(HidFieldType type) {
  switch (type) {
    case HidFieldType::U8:
    case HidFieldType::I8:
      return 1;
    case HidFieldType::U16LE:
    case HidFieldType::U16BE:
    case HidFieldType::I16LE:
    case HidFieldType::I16BE:
      return 2;
    default:
      return 4;
  }
}

std::vector<std::string> HidReportMap::channels() const {
  std::vector<std::string> names;
  for (const HidReportField& field : fields) names.push_back(field.channel);
  return names;
}

Result<HidReportMap> parseHidReportMap(std::string_view text) {
  if (auto problem = jsonLimitProblem(text)) return Error{*problem};
  const Json document = Json::parse(text, nullptr, false, true);
  if (document.is_discarded()) return Error{"not valid JSON"};
  if (!document.is_object()) return Error{"the report map must be a JSON object"};
  std::string problems;
  auto problem = [&](const std::string& line) {
    problems += (problems.empty() ? "" : "\n") + line;
  };
  HidReportMap map;
  static const std::set<std::string, std::less<>> kKeys = {
      "format",     "name",       "vendorId", "productId",   "hand",  "reportId",
      "reportSize", "sampleRate", "channels", "description", "source"};
  for (const auto& [key, value] : document.items()) {
    if (kKeys.count(key) == 0) problem(key + ": unknown field");
  }
  if (!document.contains("format") || document["format"] != std::string(kHidGloveFormat)) {
    problem("format: must be \"" + std::string(kHidGloveFormat) + "\"");
  }
  if (document.contains("name") && document["name"].is_string() &&
      !document["name"].get<std::string>().empty()) {
    map.name = document["name"].get<std::string>();
  } else {
    problem("name: a non-empty string is required");
  }
  for (const char* key : {"vendorId", "productId"}) {
    const auto value = document.contains(key) ? unsignedValue(document[key], 0xFFFF) : std::nullopt;
    if (!value) {
      problem(std::string(key) + ": required, a number 0..65535 or a string such as \"0x5d70\"");
      continue;
    }
    (std::string_view(key) == "vendorId" ? map.vendorId : map.productId) =
        static_cast<std::uint16_t>(*value);
  }
  if (!document.contains("hand") || !document["hand"].is_string() ||
      (document["hand"] != "right" && document["hand"] != "left")) {
    problem("hand: \"right\" or \"left\"");
  } else {
    map.side = document["hand"] == "left" ? Side::Left : Side::Right;
  }
  if (document.contains("reportId")) {
    const auto id = unsignedValue(document["reportId"], 255);
    if (!id) {
      problem("reportId: a number 0..255");
    } else {
      map.reportId = static_cast<std::uint8_t>(*id);
    }
  }
  const auto size =
      document.contains("reportSize") ? unsignedValue(document["reportSize"], 4096) : std::nullopt;
  if (!size || *size == 0) {
    problem("reportSize: required, 1..4096 bytes");
  } else {
    map.reportSize = *size;
  }
  if (document.contains("sampleRate")) {
    if (!document["sampleRate"].is_number() || document["sampleRate"].get<double>() < 0) {
      problem("sampleRate: a number >= 0 (Hz)");
    } else {
      map.sampleRate = document["sampleRate"].get<double>();
    }
  }
  const std::string prefix = std::string(sidePrefix(map.side)) + "Hand.";
  if (!document.contains("channels") || !document["channels"].is_array() ||
      document["channels"].empty()) {
    problem("channels: a non-empty array is required");
  } else {
    std::set<std::string, std::less<>> names;
    const Json& channels = document["channels"];
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const std::string where = "channels[" + std::to_string(i) + "]";
      const Json& entry = channels[i];
      if (!entry.is_object()) {
        problem(where + ": must be an object");
        continue;
      }
      HidReportField field;
      bool ok = true;
      for (const auto& [key, value] : entry.items()) {
        if (key != "name" && key != "offset" && key != "type" && key != "bits" && key != "min" &&
            key != "max") {
          problem(where + "." + key + ": unknown field");
          ok = false;
        }
      }
      if (!entry.contains("name") || !entry["name"].is_string() ||
          entry["name"].get<std::string>().empty()) {
        problem(where + ".name: a non-empty string is required");
        ok = false;
      } else {
        const std::string name = entry["name"].get<std::string>();
        if (name.rfind("rHand.", 0) == 0 || name.rfind("lHand.", 0) == 0) {
          problem(where + ".name: '" + name + "' must not name a hand (the map's \"hand\" does)");
          ok = false;
        }
        field.channel = prefix + name;
        if (!names.insert(field.channel).second) {
          problem(where + ".name: '" + name + "' appears twice");
          ok = false;
        }
      }
      const auto offset =
          entry.contains("offset") ? unsignedValue(entry["offset"], 4095) : std::nullopt;
      if (!offset) {
        problem(where + ".offset: required, a byte offset");
        ok = false;
      } else {
        field.offset = *offset;
      }
      bool typed = false;
      if (entry.contains("type") && entry["type"].is_string()) {
        const std::string type = entry["type"].get<std::string>();
        for (const TypeName& candidate : kTypes) {
          if (candidate.name == type) {
            field.type = candidate.type;
            typed = true;
          }
        }
      }
      if (!typed) {
        problem(where + ".type: one of u8, i8, u16le, u16be, i16le, i16be, u32le, u32be, f32le");
        ok = false;
      }
      if (entry.contains("bits")) {
        const Json& bits = entry["bits"];
        const bool shaped = bits.is_array() && bits.size() == 2 && bits[0].is_number_unsigned() &&
                            bits[1].is_number_unsigned();
        const std::size_t width = 8 * hidFieldSize(field.type);
        if (!shaped || bits[1].get<std::size_t>() == 0 ||
            bits[0].get<std::size_t>() + bits[1].get<std::size_t>() > width ||
            field.type == HidFieldType::F32LE) {
          problem(where + ".bits: [first bit, bit count] inside the " + std::to_string(width) +
                  "-bit integer field");
          ok = false;
        } else {
          field.bitOffset = bits[0].get<std::uint8_t>();
          field.bitCount = bits[1].get<std::uint8_t>();
        }
      }
      const auto [low, high] = fieldRange(field.type, field.bitCount);
      field.min = low;
      field.max = high;
      for (const char* key : {"min", "max"}) {
        if (!entry.contains(key)) continue;
        if (!entry[key].is_number()) {
          problem(where + "." + key + ": must be a number");
          ok = false;
          continue;
        }
        (std::string_view(key) == "min" ? field.min : field.max) = entry[key].get<double>();
      }
      if (ok && field.min == field.max) {
        problem(where + ": min and max are equal");
        ok = false;
      }
      if (ok && map.reportSize > 0 && field.offset + hidFieldSize(field.type) > map.reportSize) {
        problem(where + ".offset: " + std::to_string(field.offset) + " + " +
                std::to_string(hidFieldSize(field.type)) + " bytes do not fit in a report of " +
                std::to_string(map.reportSize) + " bytes");
        ok = false;
      }
      if (ok && map.reportId && field.offset == 0) {
        problem(where + ".offset: byte 0 holds the report id");
        ok = false;
      }
      if (ok) map.fields.push_back(std::move(field));
    }
  }
  if (!problems.empty()) return Error{problems};
  return map;
}

HidReportStatus decodeHidReport(const HidReportMap& map, std::span<const std::uint8_t> report,
                                std::span<float> values) {
  if (report.size() < map.reportSize) return HidReportStatus::TooShort;
  if (map.reportId && report[0] != *map.reportId) return HidReportStatus::WrongReportId;
  const std::size_t count = std::min(values.size(), map.fields.size());
  for (std::size_t i = 0; i < count; ++i) {
    const HidReportField& field = map.fields[i];
    values[i] = static_cast<float>((rawValue(field, report) - field.min) / (field.max - field.min));
    if (!std::isfinite(values[i])) return HidReportStatus::NotANumber;  // found by fuzz_devices
  }
  return HidReportStatus::Ok;
}

void encodeHidReport(const HidReportMap& map, std::span<const float> values,
                     std::span<std::uint8_t> report) {
  if (report.size() < map.reportSize) return;
  if (map.reportId) report[0] = *map.reportId;
  const std::size_t count = std::min(values.size(), map.fields.size());
  for (std::size_t i = 0; i < count; ++i) {
    const HidReportField& field = map.fields[i];
    const double raw = field.min + static_cast<double>(values[i]) * (field.max - field.min);
    if (field.type == HidFieldType::F32LE) {
      const auto value = static_cast<float>(raw);
      std::uint32_t bits = 0;
      std::memcpy(&bits, &value, sizeof bits);
      writeUnsigned(report, field.offset, field.type, bits);
      continue;
    }
    const auto [low, high] = fieldRange(field.type, field.bitCount);
    const double clamped = std::clamp(std::round(raw), low, high);
    if (field.bitCount > 0) {
      const std::uint32_t mask =
          ((field.bitCount >= 32 ? 0xFFFFFFFFu : (1u << field.bitCount) - 1u)) << field.bitOffset;
      std::uint32_t bits = readUnsigned(report, field.offset, field.type) & ~mask;
      bits |= (static_cast<std::uint32_t>(clamped) << field.bitOffset) & mask;
      writeUnsigned(report, field.offset, field.type, bits);
    } else if (isSigned(field.type)) {
      writeUnsigned(report, field.offset, field.type,
                    static_cast<std::uint32_t>(static_cast<std::int32_t>(clamped)));
    } else {
      writeUnsigned(report, field.offset, field.type, static_cast<std::uint32_t>(clamped));
    }
  }
}

}  // namespace signwright::devices
