#pragma once
// What every plugin interface shares: the base class, the context a factory receives, the owning
// pointer that keeps a plugin's library loaded, and the helpers that keep exceptions inside a
// plugin.
//
// Rules of the boundary (docs/plugins.md):
// - Every function an interface declares is noexcept, and so must be every override: an exception
//   never leaves a plugin. Failures are values (Result, Status) whose message says what went wrong.
// - Values returned by a plugin are plain data (strings, vectors, JSON documents). Never hand the
//   host a std::function, a std::shared_ptr or a pointer into the plugin's static data: their code
//   or storage would go away when the library is unloaded.
// - Each interface follows the Corrade/Magnum pattern: public non-virtual functions check the
//   preconditions (and the plugin's answers) once, then call a private virtual do...() function
//   that the plugin overrides.

#include <exception>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include <nlohmann/json.hpp>

#include "signwright/kernel/plugin/abi.hpp"
#include "signwright/kernel/plugin/setting_rule.hpp"
#include "signwright/kernel/result.hpp"

namespace signwright::plugin {

// What the host passes to a plugin's factory.
struct PluginContext {
  std::string id;           // the plugin's id, from its metadata
  std::string libraryPath;  // absolute path of the plugin's library
  // Where the plugin's data files go: a folder beside the library named like it without its
  // extension (<plugins>/sw_avatar_x/ for <plugins>/sw_avatar_x.so). It may not exist.
  std::string dataDirectory;
  // The metadata's configuration defaults with the caller's overrides applied: a JSON object whose
  // keys are exactly the metadata's configuration keys.
  nlohmann::ordered_json configuration = nlohmann::ordered_json::object();
  // What the keys the metadata declares a type for take: the plugin checks values it is given
  // later (a device's open options) by them.
  SettingRules configurationRules;
};

// Base of every interface. Objects are not copyable: they are owned through PluginPtr.
class PluginInterface {
 public:
  virtual ~PluginInterface() = default;
  PluginInterface(const PluginInterface&) = delete;
  PluginInterface& operator=(const PluginInterface&) = delete;

 protected:
  PluginInterface() = default;
};

// Deletes an object made by a plugin, then lets go of the plugin's library: the object's code (its
// destructor, its virtual functions) stays mapped for as long as the object lives, and not longer
// (a PluginPtr that was reset() holds no library).
struct PluginDeleter {
  std::shared_ptr<const void> library;  // empty for objects that do not come from a plugin
  void operator()(PluginInterface* object) noexcept {
    delete object;
    library.reset();
  }
};

// An object made by a plugin. Convert to std::shared_ptr freely: the deleter (and with it the
// library) goes along.
template <typename Interface>
using PluginPtr = std::unique_ptr<Interface, PluginDeleter>;

// What the factory alias returns and how it is called. The per-interface export macro (export.hpp)
// generates this function around the plugin's own factory.
using FactoryResult = Result<std::unique_ptr<PluginInterface>>;
using PluginFactory = FactoryResult(const PluginContext& context) noexcept;

// Runs `work` (returning a Result or a Status) and turns an exception escaping from it into an
// Error "<what>: <exception message>". Use it in a do...() override that calls code which throws
// (nlohmann::json accessors, std::stoi, allocation), so the exception ends inside the plugin.
template <typename Work>
auto guarded(std::string_view what, Work&& work) noexcept -> decltype(work()) {
  try {
    return std::forward<Work>(work)();
  } catch (const std::exception& exception) {
    return Error{std::string(what) + ": " + exception.what()};
  } catch (...) {
    return Error{std::string(what) + ": an exception of unknown type"};
  }
}

namespace detail {

template <typename Interface, typename Object>
FactoryResult adoptObject(std::unique_ptr<Object> object) {
  static_assert(std::is_base_of_v<Interface, Object>,
                "the factory must make an object of the interface its export macro names");
  if (!object) return Error{"returned no object"};
  return std::unique_ptr<PluginInterface>(std::move(object));
}

template <typename Interface, typename Object>
FactoryResult adoptObject(Result<std::unique_ptr<Object>> made) {
  if (!made.ok()) return made.error();
  return adoptObject<Interface>(std::move(made).value());
}

// Calls a plugin's factory; an exception ends here, inside the plugin.
template <typename Interface, typename Factory>
FactoryResult callFactory(Factory& factory, const PluginContext& context) noexcept {
  try {
    return adoptObject<Interface>(factory(context));
  } catch (const std::exception& exception) {
    return Error{std::string("threw an exception: ") + exception.what()};
  } catch (...) {
    return Error{"threw an exception of unknown type"};
  }
}

}  // namespace detail
}  // namespace signwright::plugin
