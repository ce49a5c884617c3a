#include "cli/ShellCommand.h"

namespace relact::internal {

// Replaced by the interactive shell (issue 6) within this session.
int shellCommand(const CommandLine&) { throw UsageError("'shell' is not available in this build"); }

}  // namespace relact::internal
