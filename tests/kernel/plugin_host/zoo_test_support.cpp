#include "zoo_test_support.hpp"

#include <dlfcn.h>

namespace signwright::plugin::test {

std::filesystem::path zooDirectory() {
  return SIGNWRIGHT_PLUGIN_ZOO_DIR;
}

std::filesystem::path zooLibrary(const std::string& name) {
  return zooDirectory() / (name + ".so");
}

std::unique_ptr<PluginRegistry> zooRegistry(bool load) {
  auto registry = std::make_unique<PluginRegistry>(
      std::vector<SearchDirectory>{{zooDirectory(), SearchOrigin::Option, true}});
  registry->discover();
  if (load) registry->loadAll();
  return registry;
}

bool isMapped(const std::filesystem::path& library) {
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  ::dlclose(handle);  // RTLD_NOLOAD still counts a reference
  return true;
}

}  // namespace signwright::plugin::test
