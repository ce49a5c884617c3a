#include "cli/ShellScenarioWatch.h"

namespace relact::internal {

std::string sightingNotice(const Sighting& sighting) {
  return std::string("shell: the scenario's ") + (sighting.goal ? "goal " : "fail fact ") +
         toString(sighting.pattern) + " holds (the shell keeps running)";
}

}  // namespace relact::internal
