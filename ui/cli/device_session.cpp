#include "device_session.hpp"

#include <cmath>
#include <cstdlib>

#include "lexicon_access.hpp"
#include "signwright/devices/simulators/simulated_gloves.hpp"

namespace signwright::cli {

app::DeviceSession openDeviceSession(const CommandContext& ctx) {
  return app::openDeviceSession(sessionOptions(ctx));
}

std::optional<app::ChosenDevice> chooseDevice(const CommandContext& ctx, const Arguments& args,
                                              app::DeviceSession& session, int& exitCode) {
  const auto id = args.option("--device");
  if (!id || id->empty()) {
    exitCode = ctx.fail(kExitBadInput,
                        "--device ID is required (`signwright devices` lists them; try sim:5dt)");
    return std::nullopt;
  }
  auto options = app::parseDeviceOptions(args.all("--option"));
  if (!options) {
    exitCode = ctx.fail(kExitBadInput, "--option " + options.error().message);
    return std::nullopt;
  }
  auto chosen =
      app::chooseDevice(session, {*id, args.option("--driver"), std::move(options).value()});
  if (!chosen) {
    exitCode = ctx.fail(kExitFailed, chosen.error().message);
    return std::nullopt;
  }
  // A simulated glove's options are read before it opens, so that one out of range is bad
  // input (exit 2), not a device that failed to open.
  if (const auto simulation = chosen->options.find("simulation");
      chosen->entry.simulated() && simulation != chosen->options.end()) {
    if (auto checked = devices::parseSimulationOptions(*simulation); !checked) {
      exitCode = ctx.fail(kExitBadInput, "--option " + checked.error().message);
      return std::nullopt;
    }
  }
  return std::move(chosen).value();
}

std::optional<DeviceCommandStart> startDeviceCommand(const CommandContext& ctx,
                                                     const Arguments& args, int& exitCode) {
  if (const auto out = args.option("--out")) {
    if (const std::string problem = outputFileProblem(*out); !problem.empty()) {
      exitCode = ctx.fail(kExitBadInput, "--out " + problem);
      return std::nullopt;
    }
  }
  app::DeviceSession session = openDeviceSession(ctx);
  auto chosen = chooseDevice(ctx, args, session, exitCode);
  if (!chosen) return std::nullopt;
  return DeviceCommandStart{std::move(session), std::move(*chosen),
                            app::deviceUser(args.option("--user"))};
}

std::optional<double> positiveOption(const CommandContext& ctx, const Arguments& args,
                                     const char* name, double fallback, int& exitCode) {
  const auto text = args.option(name);
  if (!text) return fallback;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (end == text->c_str() || *end != '\0' || !std::isfinite(value) || value <= 0.0) {
    exitCode =
        ctx.fail(kExitBadInput, std::string(name) + ": '" + *text + "' is not a positive number");
    return std::nullopt;
  }
  return value;
}

}  // namespace signwright::cli
