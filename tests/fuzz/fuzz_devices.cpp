// The glove packet codecs (devices/codecs): a byte stream as a glove or a firmware could send it.
// The first byte chooses the codec, the rest is the stream: OpenGloves lines, CyberGlove records
// cut by the framer, 5DT reports, HID reports decoded with a map (a fixed one, or a map document
// read from the stream itself, structured by fuzz_generate.hpp). A decoded packet encodes again.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzz_generate.hpp"
#include "signwright/devices/codecs/cyberglove.hpp"
#include "signwright/devices/codecs/fivedt.hpp"
#include "signwright/devices/codecs/hid_report_map.hpp"
#include "signwright/devices/codecs/opengloves.hpp"

namespace dev = signwright::devices;

namespace {

void openGloves(std::string_view stream, std::uint16_t maxAnalog) {
  while (!stream.empty()) {
    const std::size_t end = std::min(stream.find('\n'), stream.size());
    const std::string_view line = stream.substr(0, end);
    stream.remove_prefix(std::min(end + 1, stream.size()));
    dev::OpenGlovesInput input;
    dev::OpenGlovesInfo info;
    const auto decoded = dev::decodeOpenGloves(line, maxAnalog, input, info);
    if (decoded.kind == dev::OpenGlovesPacketKind::Malformed) {
      if (decoded.offset > line.size() || decoded.why == nullptr || *decoded.why == '\0')
        signwright::fuzz::failed("a malformed OpenGloves line without a place and a reason", line);
      continue;
    }
    if (decoded.kind == dev::OpenGlovesPacketKind::Input) {
      std::array<char, 512> out{};
      const std::size_t length = dev::encodeOpenGloves(input, out);
      if (length == 0) signwright::fuzz::failed("a decoded OpenGloves packet did not encode", line);
      dev::OpenGlovesInput again;
      dev::OpenGlovesInfo againInfo;
      const auto reread = dev::decodeOpenGloves(std::string_view(out.data(), length - 1), maxAnalog,
                                                again, againInfo);
      if (reread.kind != dev::OpenGlovesPacketKind::Input || again.curl != input.curl ||
          again.curlPresent != input.curlPresent || again.buttons != input.buttons)
        signwright::fuzz::failed("an OpenGloves packet encoded did not decode the same", line);
    }
    std::array<float, dev::kOpenGlovesFingers> force{};
    dev::decodeForceFeedback(line, force);
    for (float f : force) {
      if (!(f >= 0.0f && f <= 1.0f))
        signwright::fuzz::failed("force feedback outside [0, 1]", line);
    }
  }
}

void cyberGlove(std::span<const std::uint8_t> stream, std::uint8_t sensors, bool status) {
  dev::CyberGloveFramer framer(sensors, status);
  framer.feed(stream, [&](const dev::CyberGloveRecord& record) {
    if (record.count > dev::kCyberGloveMaxSensors || record.payloadSize > record.payload.size())
      signwright::fuzz::failed("a CyberGlove record larger than its arrays", "");
  });
}

void fiveDt(std::span<const std::uint8_t> stream, std::uint8_t sensors) {
  dev::FiveDtValues values{};
  const auto status = dev::decodeFiveDtReport(stream, sensors, values);
  if (status == dev::FiveDtReportStatus::Ok && stream.size() == dev::kFiveDtReportSize) {
    std::array<std::uint8_t, dev::kFiveDtReportSize> out{};
    dev::encodeFiveDtReport(values, out);
    dev::FiveDtValues again{};
    if (dev::decodeFiveDtReport(out, sensors, again) != dev::FiveDtReportStatus::Ok ||
        again != values)
      signwright::fuzz::failed("a 5DT report encoded did not decode the same", "");
  }
  (void)dev::fiveDtProductName(dev::decodeFiveDtProduct(
      static_cast<std::uint16_t>(stream.size() >= 2 ? (stream[0] << 8) | stream[1] : 0)));
}

void hidReport(const dev::HidReportMap& map, std::span<const std::uint8_t> report) {
  std::vector<float> values(map.fields.size());
  if (dev::decodeHidReport(map, report, values) != dev::HidReportStatus::Ok) return;
  for (float v : values) {
    if (!std::isfinite(v)) signwright::fuzz::failed("a HID field decoded as no number", "");
  }
}

const dev::HidReportMap& fixedMap() {
  static const dev::HidReportMap map = [] {
    auto parsed = dev::parseHidReportMap(R"({"format": "signwright.hidglove/1", "name": "t",
      "vendorId": 1, "productId": 2, "hand": "right", "reportId": 3, "reportSize": 16,
      "channels": [{"name": "index.flexion", "offset": 1, "type": "u8"},
        {"name": "middle.flexion", "offset": 2, "type": "i16le", "min": -1000, "max": 1000},
        {"name": "ring.flexion", "offset": 4, "type": "f32le", "min": 0, "max": 2},
        {"name": "pinky.flexion", "offset": 8, "type": "u32be", "min": 0, "max": 100000},
        {"name": "thumb.flexion", "offset": 12, "type": "u8", "bits": [4, 4]}]})");
    if (!parsed) signwright::fuzz::failed("the fixed HID map did not read", parsed.error().message);
    return *parsed;
  }();
  return map;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t choice = data[0];
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  const std::string_view text(reinterpret_cast<const char*>(stream.data()), stream.size());
  switch (choice % 5) {
    case 0:
      openGloves(text, (choice & 0x80) != 0 ? 4095 : 1023);
      break;
    case 1:
      cyberGlove(stream, static_cast<std::uint8_t>(choice >> 3), (choice & 0x04) != 0);
      break;
    case 2:
      fiveDt(stream, static_cast<std::uint8_t>(choice >> 3));
      break;
    case 3:
      hidReport(fixedMap(), stream);
      break;
    default: {
      // A HID map document (structured: deep, huge, extreme numbers), then a report decoded with
      // it.
      const std::string document = signwright::fuzz::structuredDocument(
          stream.data(), stream.size(),
          R"({"format": "signwright.hidglove/1", "name": "t", "vendorId": 1, "productId": 2,
            "hand": "left", "reportSize": 4, "channels": [{"name": "index.flexion", "offset": 0,
            "type": "u16le", "min": 0, "max": 4095}]})");
      auto map = dev::parseHidReportMap(document);
      if (!map) {
        signwright::fuzz::checkProblems(map.error().message);
        break;
      }
      hidReport(*map, stream);
      break;
    }
  }
  return 0;
}
