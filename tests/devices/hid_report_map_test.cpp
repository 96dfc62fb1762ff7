// Report map files for HID gloves: the bundled example, every field type, and errors that name
// their JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "device_test_support.hpp"
#include "signwright/devices/channel_meaning.hpp"
#include "signwright/devices/codecs/hid_report_map.hpp"

namespace signwright::devices {
namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(HidReportMapExample, ParsesAndNamesHandChannels) {
  auto map = parseHidReportMap(
      readFile(test::sourceDirectory() / "devices/drivers/hid_glove/maps/example_flex_glove.json"));
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->vendorId, 0x1209);
  EXPECT_EQ(map->productId, 0x0001);
  EXPECT_EQ(map->reportId, 1);
  ASSERT_EQ(map->fields.size(), 9u);
  EXPECT_EQ(map->fields[1].channel, "rHand.index.flexion");
  EXPECT_EQ(parseChannelName(map->fields[6].channel).kind, ChannelKind::Abduction);
  EXPECT_DOUBLE_EQ(map->fields[6].max, 255.0);  // the u8's own range by default
}

TEST(HidReportMapFields, DecodeEveryTypeAndBitField) {
  const std::string json = R"({
    "format": "signwright.hidglove/1", "name": "t", "vendorId": 1, "productId": "0x2", "hand": "left",
    "reportSize": 16,
    "channels": [
      {"name": "a", "offset": 0, "type": "u8"},
      {"name": "b", "offset": 1, "type": "i8", "min": -100, "max": 100},
      {"name": "c", "offset": 2, "type": "u16be", "min": 0, "max": 1000},
      {"name": "d", "offset": 4, "type": "i16le", "min": -1000, "max": 1000},
      {"name": "e", "offset": 6, "type": "u8", "bits": [4, 4]},
      {"name": "f", "offset": 6, "type": "u8", "bits": [0, 4]},
      {"name": "g", "offset": 7, "type": "f32le", "min": 0, "max": 2},
      {"name": "h", "offset": 11, "type": "u32be", "min": 0, "max": 100000}
    ]})";
  auto map = parseHidReportMap(json);
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(map->side, Side::Left);
  EXPECT_EQ(map->fields[0].channel, "lHand.a");
  const std::vector<float> values = {0.5f, 0.75f, 0.25f, 0.1f, 1.0f, 0.2f, 0.5f, 0.3f};
  std::vector<std::uint8_t> report(16, 0);
  encodeHidReport(*map, values, report);
  std::vector<float> decoded(values.size());
  ASSERT_EQ(decodeHidReport(*map, report, decoded), HidReportStatus::Ok);
  EXPECT_NEAR(decoded[0], 0.5f, 1.0f / 255);
  EXPECT_NEAR(decoded[1], 0.75f, 1.0f / 200);
  EXPECT_NEAR(decoded[2], 0.25f, 1e-3f);
  EXPECT_EQ(report[2], 250 >> 8);  // big-endian 250
  EXPECT_EQ(report[3], 250 & 0xFF);
  EXPECT_NEAR(decoded[3], 0.1f, 1e-3f);
  EXPECT_FLOAT_EQ(decoded[4], 1.0f);  // both nibbles of one byte
  EXPECT_NEAR(decoded[5], 0.2f, 1.0f / 15);
  EXPECT_FLOAT_EQ(decoded[6], 0.5f);
  EXPECT_NEAR(decoded[7], 0.3f, 1e-4f);
  EXPECT_EQ(decodeHidReport(*map, {report.data(), 10}, decoded), HidReportStatus::TooShort);
}

TEST(HidReportMapReportId, MustMatchTheFirstByte) {
  auto map = parseHidReportMap(
      R"({"format": "signwright.hidglove/1", "name": "t", "vendorId": 1, "productId": 2,
    "hand": "right", "reportId": 3, "reportSize": 2, "channels": [{"name": "index.flexion", "offset": 1, "type": "u8"}]})");
  ASSERT_TRUE(map.ok()) << map.error().message;
  std::vector<float> value(1);
  const std::vector<std::uint8_t> right = {3, 255};
  const std::vector<std::uint8_t> wrong = {4, 255};
  EXPECT_EQ(decodeHidReport(*map, right, value), HidReportStatus::Ok);
  EXPECT_FLOAT_EQ(value[0], 1.0f);
  EXPECT_EQ(decodeHidReport(*map, wrong, value), HidReportStatus::WrongReportId);
}

TEST(HidReportMapErrors, NameTheirJsonPath) {
  auto map = parseHidReportMap(
      R"({"format": "signwright.hidglove/1", "name": "", "vendorId": "0xZZ", "productId": 70000,
    "hand": "both", "reportSize": 4, "colour": 1,
    "channels": [{"name": "a", "offset": 3, "type": "u16le"}, {"name": "a", "offset": 0, "type": "u8"},
                 {"name": "rHand.b", "offset": 0, "type": "u7"}, {"name": "c", "offset": 0, "type": "u8", "bits": [6, 4]},
                 {"name": "d", "offset": 0, "type": "u8", "min": 3, "max": 3}]})");
  ASSERT_FALSE(map.ok());
  const std::string& message = map.error().message;
  for (const char* expected :
       {"colour: unknown field", "name: a non-empty string", "vendorId: required",
        "productId: required", "hand: \"right\" or \"left\"",
        "channels[0].offset: 3 + 2 bytes do not fit in a report of 4 bytes",
        "channels[1].name: 'a' appears twice", "channels[2].name: 'rHand.b' must not name a hand",
        "channels[2].type: one of", "channels[3].bits:", "channels[4]: min and max are equal"}) {
    EXPECT_NE(message.find(expected), std::string::npos) << expected << "\nin:\n" << message;
  }
  EXPECT_FALSE(parseHidReportMap("not json").ok());
}

// A float field holding NaN or an infinity is no reading: the report is refused, never passed on
// as a NaN finger angle (found by fuzz_devices).
TEST(HidReportMap, AFloatFieldThatIsNoNumberRefusesTheReport) {
  auto map = parseHidReportMap(
      R"({"format": "signwright.hidglove/1", "name": "t", "vendorId": 1, "productId": 2,
    "hand": "right", "reportSize": 4, "channels": [{"name": "index.flexion", "offset": 0,
    "type": "f32le", "min": 0, "max": 2}]})");
  ASSERT_TRUE(map.ok()) << map.error().message;
  std::vector<float> value(1);
  const std::vector<std::uint8_t> one = {0x00, 0x00, 0x80, 0x3f};       // 1.0f
  const std::vector<std::uint8_t> nan = {0x00, 0x00, 0xc0, 0x7f};       // NaN
  const std::vector<std::uint8_t> infinity = {0x00, 0x00, 0x80, 0x7f};  // +inf
  EXPECT_EQ(decodeHidReport(*map, one, value), HidReportStatus::Ok);
  EXPECT_FLOAT_EQ(value[0], 0.5f);
  EXPECT_EQ(decodeHidReport(*map, nan, value), HidReportStatus::NotANumber);
  EXPECT_EQ(decodeHidReport(*map, infinity, value), HidReportStatus::NotANumber);
}

// A map document is bounded as every document is (docs/formats.md, "Limits of what is read").
TEST(HidReportMap, ADeeplyNestedMapIsRefusedWithItsOffset) {
  auto map = parseHidReportMap(std::string(100000, '['));
  ASSERT_FALSE(map.ok());
  EXPECT_EQ(map.error().message,
            "(document): arrays and objects nested deeper than 64 at offset 64");
}

}  // namespace
}  // namespace signwright::devices
