#pragma once
// `relact new-activity NAME [--threaded] [--dir DIR]`: a new plugin folder from templates/.
#include "cli/CommandLine.h"

namespace relact::internal {

int newActivityCommand(const CommandLine& cl);

}  // namespace relact::internal
