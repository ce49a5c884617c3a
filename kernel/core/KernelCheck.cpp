// `relact check`'s look at the activities: each initial fact that names an activity type is
// built and configured as a run would at its first tick, so that a misspelt or mistyped
// parameter is found before the run, not as an error fact during it.
#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace relact::internal {

std::vector<std::string> Kernel::configureInitialActivities() {
  std::vector<Fact> initial = scenario_.facts;
  initial.insert(initial.end(), scenario_.rules.facts().begin(), scenario_.rules.facts().end());
  std::vector<std::string> failed;
  for (const Fact& fact : initial) {
    const ActivityType* type = fact.negated ? nullptr : loader_.find(fact.symbols.front());
    if (!type) continue;
    ActivityHost host(services(), fact, *type);
    host.configureOnly();
    const int state = host.stateNumber();
    if (state == ERROR || state == FILEERR || state == MOVEERR) {
      Fact pattern;
      pattern.symbols = stateTupleFor(state, fact.symbols);
      for (const std::string& text : query(pattern.tupleString())) failed.push_back(text);
    }
    host.stop(options_.workerStopTimeout);
  }
  return failed;
}

}  // namespace relact::internal
