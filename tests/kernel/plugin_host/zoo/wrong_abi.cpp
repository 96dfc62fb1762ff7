// A notation system built as if against a newer kernel: it exports plugin ABI version
// kPluginAbiVersion + 1, so the host refuses it before calling its factory.
#include <memory>

#include "signwright/kernel/plugin/export.hpp"

namespace {

signwright::Result<std::unique_ptr<signwright::plugin::NotationSystem>> createNothing(
    const signwright::plugin::PluginContext&) {
  return signwright::Error{"the host must refuse this plugin before calling its factory"};
}

}  // namespace

SIGNWRIGHT_PLUGIN_DETAIL_HANDSHAKE(signwright::plugin::kPluginAbiVersion + 1,
                                   SIGNWRIGHT_NOTATION_SYSTEM_INTERFACE_ID)
SIGNWRIGHT_PLUGIN_DETAIL_FACTORY(signwright::plugin::NotationSystem, createNothing)
