#pragma once
// What the device commands (devices, capture, calibrate) share on the command line: the session's
// devices (app/device_choice.hpp) from --plugins, the device from --device/--driver with the driver
// options of --option KEY=VALUE, the user from --user, and number options. Failures are reported
// through ctx and set exitCode.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "signwright/app/device_choice.hpp"

namespace signwright::cli {

app::DeviceSession openDeviceSession(const CommandContext& ctx);

// Resolves --device (required) and --driver, makes the driver, parses the --option values
// (KEY=VALUE: VALUE is JSON when it parses as JSON, a string otherwise; dots in KEY make nested
// objects, "simulation.motion=fist"). Exit 2 for usage, 1 for a device that is not there.
std::optional<app::ChosenDevice> chooseDevice(const CommandContext& ctx, const Arguments& args,
                                              app::DeviceSession& session, int& exitCode);

// What capture and calibrate start with: --out checked before anything is recorded (exit 2), the
// device chosen, and who the user is (--user NAME, else $USER, else "default").
struct DeviceCommandStart {
  app::DeviceSession session;
  app::ChosenDevice chosen;
  std::string user;
};
std::optional<DeviceCommandStart> startDeviceCommand(const CommandContext& ctx,
                                                     const Arguments& args, int& exitCode);

// A positive number option (seconds, degrees, hertz); nullopt and exit 2 when it is not one.
std::optional<double> positiveOption(const CommandContext& ctx, const Arguments& args,
                                     const char* name, double fallback, int& exitCode);

}  // namespace signwright::cli
