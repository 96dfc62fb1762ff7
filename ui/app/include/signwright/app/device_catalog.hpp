#pragma once
// The application's view of input devices: every input-device plugin the registry loads, the
// devices each driver can open now (simulated ones included), and which driver a device id belongs
// to. The command line (`signwright devices`, `capture`, `calibrate`) and the editor go through it.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "signwright/kernel/plugin/input_device.hpp"
#include "signwright/kernel/result.hpp"
#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::app {

struct CatalogEntry {
  std::string driver;  // plugin id, "org.signwright.device.5dt"
  plugin::DeviceDescription device;
  bool simulated() const { return device.id.rfind("sim:", 0) == 0; }
};

struct DriverProblem {
  std::string driver;
  std::string why;
};

class DeviceCatalog {
 public:
  // Loads every plugin of the registry (if not loaded yet) and keeps the input-device ones.
  explicit DeviceCatalog(plugin::PluginRegistry& registry);

  // Plugin ids of the input-device drivers, in load order.
  const std::vector<std::string>& drivers() const { return drivers_; }
  // Drivers that could not be loaded or made ("missing hidapi", a refused plugin).
  const std::vector<DriverProblem>& problems() const { return problems_; }

  // The devices every driver (or the one named) can open now.
  std::vector<CatalogEntry> list(std::optional<std::string_view> driver = std::nullopt);

  // The driver of a device id. `driver` (a plugin id, or its last dotted part such as "5dt")
  // narrows the search; without it, an id that two drivers offer (a serial port both serial
  // gloves could be on) is ambiguous and the error says to choose.
  Result<CatalogEntry> resolve(std::string_view deviceId,
                               std::optional<std::string_view> driver = std::nullopt);

  // A new driver object of its own, to open a device with.
  Result<plugin::PluginPtr<plugin::InputDevice>> create(std::string_view driver);

  // Accepts a plugin id or its short name ("5dt", "opengloves").
  std::optional<std::string> driverNamed(std::string_view name) const;

 private:
  plugin::PluginRegistry& registry_;
  std::vector<std::string> drivers_;
  std::vector<DriverProblem> problems_;
};

}  // namespace signwright::app
