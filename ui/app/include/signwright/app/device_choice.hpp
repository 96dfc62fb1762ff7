#pragma once
// Choosing an input device (docs/devices.md): the session's device catalogue, the device and
// driver a person named with the driver options they gave, and who they are. The command line's
// devices, capture and calibrate commands go through it.

#include <memory>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "signwright/app/device_catalog.hpp"
#include "signwright/app/session.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::app {

// The session's input devices: its plugins, and the catalogue of the input-device ones.
struct DeviceSession {
  std::unique_ptr<plugin::PluginRegistry> registry;
  std::unique_ptr<DeviceCatalog> catalog;
};
DeviceSession openDeviceSession(const SessionOptions& options);

// What a person asked for: a device id ("sim:5dt"), optionally its driver (a plugin id or its last
// dotted part, "5dt"), and the driver's open options.
struct DeviceRequest {
  std::string device;
  std::optional<std::string> driver;
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
};

struct ChosenDevice {
  CatalogEntry entry;
  plugin::PluginPtr<plugin::InputDevice> driver;
  nlohmann::ordered_json options = nlohmann::ordered_json::object();
  // The key calibrations are stored under: "<driver id>:<device id>".
  std::string calibrationKey() const { return entry.driver + ":" + entry.device.id; }
};

// The device's driver, made, with the request's options. The error says which device or driver is
// not there.
Result<ChosenDevice> chooseDevice(DeviceSession& session, DeviceRequest request);

// Driver options from KEY=VALUE assignments: VALUE is JSON when it parses as JSON, a string
// otherwise; dots in KEY make nested objects ("simulation.motion=fist"). The error names the first
// assignment that is not KEY=VALUE ("baud: expected KEY=VALUE (baud=921600)").
Result<nlohmann::ordered_json> parseDeviceOptions(std::span<const std::string> assignments);

// Who the user is: `given` when it is not empty, else $USER, else "default".
std::string deviceUser(const std::optional<std::string>& given);

}  // namespace signwright::app
