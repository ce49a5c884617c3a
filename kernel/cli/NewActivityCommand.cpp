#include "cli/NewActivityCommand.h"

namespace relact::internal {

// Replaced by the template copier (issue 6) within this session.
int newActivityCommand(const CommandLine&) {
  throw UsageError("'new-activity' is not available in this build");
}

}  // namespace relact::internal
