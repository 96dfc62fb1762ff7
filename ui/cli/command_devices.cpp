// signwright devices [--json] [--driver NAME] [--watch SECONDS]
#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "command.hpp"
#include "device_session.hpp"

namespace signwright::cli {
namespace {

using Json = nlohmann::ordered_json;

std::string shortName(const std::string& driver) {
  const std::size_t dot = driver.rfind('.');
  return dot == std::string::npos ? driver : driver.substr(dot + 1);
}

Json deviceJson(const app::CatalogEntry& entry) {
  return {{"id", entry.device.id},
          {"name", entry.device.name},
          {"driver", entry.driver},
          {"transport", entry.device.transport},
          {"simulated", entry.simulated()},
          {"sampleRate", entry.device.sampleRate},
          {"channels", entry.device.channels}};
}

int watch(CommandContext& ctx, app::DeviceCatalog& catalog, double seconds, bool json) {
  std::vector<std::pair<std::string, plugin::PluginPtr<plugin::InputDevice>>> drivers;
  for (const std::string& id : catalog.drivers()) {
    auto driver = catalog.create(id);
    if (driver.ok()) drivers.emplace_back(id, std::move(driver).value());
  }
  // The first poll reports what is there; later ones what arrives and leaves.
  for (auto& [id, driver] : drivers) (void)driver->pollHotplug();
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (auto& [id, driver] : drivers) {
      for (const plugin::HotplugEvent& event : driver->pollHotplug()) {
        const bool arrived = event.kind == plugin::HotplugKind::Arrived;
        if (json) {
          ctx.out << Json{{"event", arrived ? "arrived" : "removed"},
                          {"driver", id},
                          {"id", event.device.id},
                          {"name", event.device.name}}
                         .dump()
                  << std::endl;
        } else {
          ctx.out << (arrived ? "arrived  " : "removed  ") << event.device.id << "  "
                  << event.device.name << " (" << shortName(id) << ")" << std::endl;
        }
      }
    }
  }
  return kExitOk;
}

int runDevices(CommandContext& ctx) {
  Arguments args(ctx.args, {"--json"}, {"--driver", "--watch"});
  if (!args.ok()) return ctx.fail(kExitBadInput, args.error());
  if (!args.positionals().empty()) return ctx.fail(kExitBadInput, "takes no arguments");
  int exitCode = kExitOk;
  std::optional<double> watchSeconds;
  if (args.option("--watch")) {
    watchSeconds = positiveOption(ctx, args, "--watch", 10.0, exitCode);
    if (!watchSeconds) return exitCode;
  }
  app::DeviceSession session = openDeviceSession(ctx);
  const auto driver = args.option("--driver");
  if (driver && !session.catalog->driverNamed(*driver)) {
    return ctx.fail(kExitBadInput,
                    "--driver " + *driver + ": no such input-device driver is loaded");
  }
  if (watchSeconds) return watch(ctx, *session.catalog, *watchSeconds, args.flag("--json"));
  const auto entries =
      session.catalog->list(driver ? std::optional<std::string_view>(*driver) : std::nullopt);
  for (const app::DriverProblem& problem : session.catalog->problems()) {
    ctx.err << "signwright: devices: " << problem.driver << ": " << problem.why << '\n';
  }
  if (args.flag("--json")) {
    Json list = Json::array();
    for (const auto& entry : entries) list.push_back(deviceJson(entry));
    Json problems = Json::array();
    for (const auto& problem : session.catalog->problems())
      problems.push_back({{"driver", problem.driver}, {"why", problem.why}});
    ctx.out << Json{{"format", "signwright.devices/1"},
                    {"drivers", session.catalog->drivers()},
                    {"devices", list},
                    {"problems", problems}}
                   .dump(2)
            << '\n';
    return kExitOk;
  }
  if (entries.empty()) {
    ctx.out << "No input devices (drivers loaded: " << session.catalog->drivers().size() << ").\n";
    return kExitOk;
  }
  std::size_t width = 2;
  for (const auto& entry : entries) width = std::max(width, entry.device.id.size());
  for (const auto& entry : entries) {
    std::string id = entry.device.id;
    id.resize(width + 2, ' ');
    std::string kind = shortName(entry.driver);
    kind.resize(12, ' ');
    char channels[32];
    std::snprintf(channels, sizeof channels, "%2zu channels  ", entry.device.channels.size());
    ctx.out << id << kind << channels << entry.device.name << '\n';
  }
  ctx.out << "\nThe sim: devices are simulated gloves that need no hardware; try\n"
             "  signwright capture --device sim:5dt --seconds 3 --out hand.json\n";
  return kExitOk;
}

const CommandRegistration kDevices{Command{
    "devices", "list the input devices (data gloves) that can be opened, simulated ones included",
    "usage: signwright devices [--json] [--driver NAME] [--watch SECONDS]\n"
    "\n"
    "Lists every device the input-device plugins can open now: gloves on USB, HID and serial "
    "ports,\n"
    "and simulated gloves (ids starting with sim:) that run the real drivers without hardware.\n"
    "A serial port is offered by every serial glove driver; pick one with --driver when opening "
    "it.\n"
    "\n"
    "  --json            machine-readable output (signwright.devices/1)\n"
    "  --driver NAME     only this driver's devices (a plugin id or its last part: 5dt, "
    "opengloves,\n"
    "                    cyberglove, hid-glove)\n"
    "  --watch SECONDS   report devices as they arrive and leave (hot-plug) for SECONDS\n",
    runDevices}};

}  // namespace
}  // namespace signwright::cli
