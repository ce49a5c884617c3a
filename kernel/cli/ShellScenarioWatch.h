#pragma once
// A scenario's goal and fail facts in a shell: they do not end the run (the user decides when
// to leave: ShellSession sets the kernel's StopPolicy::userDecides()); the shell says when each
// first holds, with the kernel's own matching (RunMonitor).
#include <string>

#include "core/RunMonitor.h"

namespace relact::internal {

/// The line the shell prints after the fact that made the goal or a fail fact hold first.
std::string sightingNotice(const Sighting& sighting);

}  // namespace relact::internal
