#include "signwright/app/device_catalog.hpp"

#include <algorithm>

namespace signwright::app {

DeviceCatalog::DeviceCatalog(plugin::PluginRegistry& registry) : registry_(registry) {
  registry_.loadAll();
  drivers_ = registry_.loaded(plugin::PluginKind::InputDevice);
  for (const plugin::PluginInfo& info : registry_.plugins()) {
    if (!info.metadata || info.metadata->kind != plugin::PluginKind::InputDevice) continue;
    if (info.state != plugin::PluginState::Loaded) {
      problems_.push_back(
          {info.metadata->id, std::string(plugin::stateName(info.state)) + ": " + info.reason});
    }
  }
}

std::optional<std::string> DeviceCatalog::driverNamed(std::string_view name) const {
  for (const std::string& id : drivers_) {
    if (id == name) return id;
  }
  for (const std::string& id : drivers_) {
    const std::size_t dot = id.rfind('.');
    if (dot != std::string::npos && std::string_view(id).substr(dot + 1) == name) return id;
  }
  return std::nullopt;
}

Result<plugin::PluginPtr<plugin::InputDevice>> DeviceCatalog::create(std::string_view driver) {
  return registry_.create<plugin::InputDevice>(driver);
}

std::vector<CatalogEntry> DeviceCatalog::list(std::optional<std::string_view> driver) {
  std::vector<CatalogEntry> entries;
  for (const std::string& id : drivers_) {
    if (driver && driverNamed(*driver) != id) continue;
    auto object = create(id);
    if (!object.ok()) {
      if (std::none_of(problems_.begin(), problems_.end(),
                       [&](const DriverProblem& p) { return p.driver == id; })) {
        problems_.push_back({id, object.error().message});
      }
      continue;
    }
    for (plugin::DeviceDescription& device : (*object)->enumerate())
      entries.push_back({id, std::move(device)});
  }
  return entries;
}

Result<CatalogEntry> DeviceCatalog::resolve(std::string_view deviceId,
                                            std::optional<std::string_view> driver) {
  std::optional<std::string> only;
  if (driver) {
    only = driverNamed(*driver);
    if (!only) {
      std::string known;
      for (const std::string& id : drivers_) known += (known.empty() ? "" : ", ") + id;
      return Error{"no input-device driver '" + std::string(*driver) +
                   "' (loaded: " + (known.empty() ? "none" : known) + ")"};
    }
  }
  std::vector<CatalogEntry> matches;
  for (CatalogEntry& entry : list(only ? std::optional<std::string_view>(*only) : std::nullopt)) {
    if (entry.device.id == deviceId) matches.push_back(std::move(entry));
  }
  if (matches.empty()) {
    // A port that is not enumerated (a symlink, a pty) can still be opened by a named driver.
    if (only)
      return CatalogEntry{*only, {std::string(deviceId), std::string(deviceId), "", {}, 0.0}};
    return Error{"no device '" + std::string(deviceId) +
                 "' (`signwright devices` lists what can be opened)"};
  }
  if (matches.size() > 1) {
    std::string drivers;
    for (const CatalogEntry& entry : matches)
      drivers += (drivers.empty() ? "" : ", ") + entry.driver;
    return Error{"'" + std::string(deviceId) + "' could be opened by several drivers (" + drivers +
                 "); choose one with --driver"};
  }
  return matches.front();
}

}  // namespace signwright::app
