#pragma once
// Reads a scenario's `share` section (docs/sharing.md) into ShareSettings.
#include <yaml-cpp/yaml.h>

#include <string>

#include "core/YamlReader.h"
#include "share/ShareSettings.h"

namespace relact::internal {

/// `scenarioName` names the kernel when the section gives no `name`. Throws InputError.
ShareSettings readShareSection(const YamlReader& yaml, const YAML::Node& node,
                               const std::string& scenarioName);

}  // namespace relact::internal
