#pragma once
// The bundled plugin folder of the build or installation that holds this harness library.
#include <string>

namespace relact::internal {

/// RELACT_PLUGIN_PATH when set; otherwise the folder next to librelact_testing.so (build tree:
/// lib/relact/plugins; installation: <prefix>/lib/relact/plugins). Empty when none exists.
std::string harnessBundledPluginFolder();

}  // namespace relact::internal
