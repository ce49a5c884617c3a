// `relact check`'s look at the activities: each initial fact that names an activity type is
// built and configured as a run would at its first tick, so that a misspelt or mistyped
// parameter is found before the run, not as an error fact during it.
#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace relact::internal {

std::vector<std::string> Kernel::configureInitialActivities() {
  std::vector<std::string> failed;
  auto configure = [&](const Fact& fact) {
    const ActivityType* type = fact.negated ? nullptr : loader_.find(fact.symbols.front());
    if (!type) return;
    ActivityHost host(services(), fact, *type);
    host.configureOnly();
    const int state = host.stateNumber();
    if (state == ERROR || state == FILEERR || state == MOVEERR) {
      Fact pattern;
      pattern.symbols = stateTupleFor(state, fact.symbols);
      for (const std::string& text : query(pattern.tupleString())) failed.push_back(text);
    }
    host.stop(options_.workerStopTimeout);
  };
  for (const Fact& fact : scenario_.facts) configure(fact);  // one at a time: may be 10^6
  for (const Fact& fact : scenario_.rules.facts()) configure(fact);
  return failed;
}

}  // namespace relact::internal
