#include "signwright/app/device_choice.hpp"

#include <cstdlib>

namespace signwright::app {

DeviceSession openDeviceSession(const SessionOptions& options) {
  DeviceSession session;
  session.registry = loadPlugins(options);
  session.catalog = std::make_unique<DeviceCatalog>(*session.registry);
  return session;
}

Result<ChosenDevice> chooseDevice(DeviceSession& session, DeviceRequest request) {
  auto entry = session.catalog->resolve(
      request.device,
      request.driver ? std::optional<std::string_view>(*request.driver) : std::nullopt);
  if (!entry.ok()) return entry.error();
  auto driver = session.catalog->create(entry->driver);
  if (!driver.ok()) return Error{entry->driver + ": " + driver.error().message};
  return ChosenDevice{std::move(entry).value(), std::move(driver).value(),
                      std::move(request.options)};
}

Result<nlohmann::ordered_json> parseDeviceOptions(std::span<const std::string> assignments) {
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  for (const std::string& assignment : assignments) {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      return Error{assignment + ": expected KEY=VALUE (baud=921600)"};
    const std::string text = assignment.substr(equals + 1);
    nlohmann::ordered_json value = nlohmann::ordered_json::parse(text, nullptr, false);
    if (value.is_discarded()) value = text;
    nlohmann::ordered_json* target = &options;
    std::string key = assignment.substr(0, equals);
    for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.')) {
      nlohmann::ordered_json& inner = (*target)[key.substr(0, dot)];
      if (!inner.is_object()) inner = nlohmann::ordered_json::object();
      target = &inner;
      key = key.substr(dot + 1);
    }
    (*target)[key] = value;
  }
  return options;
}

std::string deviceUser(const std::optional<std::string>& given) {
  if (given && !given->empty()) return *given;
  if (const char* name = std::getenv("USER"); name != nullptr && name[0] != '\0') return name;
  return "default";
}

}  // namespace signwright::app
