#pragma once
#include "cli/CommandLine.h"

namespace relact::internal {

int runCommand(const CommandLine& cl);
int checkCommand(const CommandLine& cl);
int pluginsCommand(const CommandLine& cl);

}  // namespace relact::internal
