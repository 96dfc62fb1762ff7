// An importer whose factory throws: the exception must end inside the plugin.
#include <memory>
#include <stdexcept>

#include "signwright/kernel/plugin/export.hpp"

namespace {

std::unique_ptr<signwright::plugin::Importer> createThrowing(
    const signwright::plugin::PluginContext&) {
  throw std::runtime_error("the zoo's factory throws on purpose");
}

}  // namespace

SIGNWRIGHT_PLUGIN_IMPORTER(createThrowing)
