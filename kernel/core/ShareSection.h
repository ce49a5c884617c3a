#pragma once
// Reads a scenario's `share` section (docs/sharing.md) into ShareSettings.
#include <relact/ConfigNode.h>

#include <string>

#include "share/ShareSettings.h"

namespace relact::internal {

/// `scenarioName` names the kernel when the section gives no `name`. Throws InputError.
ShareSettings readShareSection(const ConfigNode& node, const std::string& scenarioName);

}  // namespace relact::internal
