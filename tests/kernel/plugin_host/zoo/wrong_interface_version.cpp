// A renderer built against an older Renderer interface: it exports "org.signwright.Renderer/0", so
// the host refuses it before calling its factory.
#include <memory>

#include "signwright/kernel/plugin/export.hpp"

namespace {

signwright::Result<std::unique_ptr<signwright::plugin::Renderer>> createNothing(
    const signwright::plugin::PluginContext&) {
  return signwright::Error{"the host must refuse this plugin before calling its factory"};
}

}  // namespace

SIGNWRIGHT_PLUGIN_DETAIL_HANDSHAKE(signwright::plugin::kPluginAbiVersion,
                                   "org.signwright.Renderer/0")
SIGNWRIGHT_PLUGIN_DETAIL_FACTORY(signwright::plugin::Renderer, createNothing)
