#pragma once
// Shared by the zoo tests: a registry over the test-only zoo folder and a look at the process's
// loaded libraries.
#include <filesystem>
#include <memory>
#include <string>

#include "signwright/plugin_host/plugin_registry.hpp"

namespace signwright::plugin::test {

std::filesystem::path zooDirectory();
// <zoo>/<name>.so
std::filesystem::path zooLibrary(const std::string& name);
// A registry over the zoo folder alone; discovered and, when `load`, loaded.
std::unique_ptr<PluginRegistry> zooRegistry(bool load = true);
// Whether the dynamic loader has the library mapped in this process now (dlopen RTLD_NOLOAD).
bool isMapped(const std::filesystem::path& library);

}  // namespace signwright::plugin::test
