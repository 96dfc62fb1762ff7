// A plugin that exports the handshake but no factory.
#include "signwright/kernel/plugin/export.hpp"

SIGNWRIGHT_PLUGIN_DETAIL_HANDSHAKE(signwright::plugin::kPluginAbiVersion,
                                   SIGNWRIGHT_NOTATION_SYSTEM_INTERFACE_ID)
