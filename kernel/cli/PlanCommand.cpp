#include "cli/PlanCommand.h"

#include <cstdio>
#include <memory>
#include <stdexcept>

#include "cli/ScenarioOptions.h"
#include "common/InputError.h"
#include "planning/DomainReader.h"
#include "planning/EpisodeRunner.h"
#include "relational/Fact.h"

namespace relact::internal {

namespace {

long integerFlag(const CommandLine& cl, const std::string& name, long fallback, long minimum) {
  if (!cl.has(name)) return fallback;
  std::string text = cl.value(name);
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || value < minimum)
    throw UsageError("--" + name + " must be a whole number >= " + std::to_string(minimum) +
                     ", not '" + text + "'");
  return value;
}

double positiveFlag(const CommandLine& cl, const std::string& name) {
  std::string text = cl.value(name);
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(value > 0))
    throw UsageError("--" + name + " must be a positive number, not '" + text + "'");
  return value;
}

void printStep(const RapSimulator& simulator, const TraceStep& step) {
  std::printf("episode %d decision %d t=%s: %s", step.episode + 1, step.decision,
              formatNumber(step.time).c_str(), step.name.c_str());
  const StepResult& r = *step.result;
  if (r.duration > 0) std::printf(" (%s s)", formatNumber(r.duration).c_str());
  for (AtomId atom : r.terminated) std::printf(" ended %s", simulator.atomText(atom).c_str());
  for (const Observation& o : r.observations) {
    const Domain& d = simulator.domain();
    const DomainRule& rule = o.decisionRule ? d.decisionRules[o.rule] : d.worldRules[o.rule];
    std::printf(" outcome %s#%u", rule.name.c_str(), o.outcome + 1);
  }
  std::printf(" reward %s", formatNumber(r.reward).c_str());
  if (r.success) std::printf(" QUIT");
  if (r.deadEnd) std::printf(" dead end");
  std::printf("\n");
}

}  // namespace

int planCommand(const CommandLine& cl) {
  if (cl.positional.size() != 1) throw UsageError("'plan' takes one DOMAIN.g");
  if (cl.has("budget-ms") && cl.has("rollouts"))
    throw UsageError("give --budget-ms or --rollouts, not both");
  SolverOptions options;
  options.kind = cl.value("solver", "mcts");
  if (options.kind != "mcts" && options.kind != "mc" && options.kind != "exact")
    throw UsageError("--solver must be mcts, mc or exact, not '" + options.kind + "'");
  int episodes = static_cast<int>(integerFlag(cl, "episodes", 1, 1));
  auto seed = static_cast<std::uint64_t>(integerFlag(cl, "seed", 1, 0));
  options.rollouts = static_cast<int>(integerFlag(cl, "rollouts", 1000, 1));
  if (cl.has("budget-ms")) options.budgetMs = positiveFlag(cl, "budget-ms");
  bool trace = cl.hasSwitch("trace");
  return reportingErrors([&] {
    auto domain = std::make_shared<Domain>(loadDomain(cl.positional[0]));
    RapSimulator simulator(domain);
    TraceFunction tracer;
    if (trace) tracer = [&](const TraceStep& step) { printStep(simulator, step); };
    EpisodeStatistics stats;
    try {
      stats = runEpisodes(simulator, options, episodes, seed, tracer);
    } catch (const std::invalid_argument& e) {
      throw InputError(cl.positional[0], 0, 0, e.what());
    } catch (const std::runtime_error& e) {
      throw InputError(cl.positional[0], 0, 0, e.what());
    }
    std::printf("%s: %d episodes with %s: success %.3f, mean duration %.3f s, mean return %.3f, "
                "%.2f decisions, %.3f ms per decision\n",
                cl.positional[0].c_str(), stats.episodes, options.kind.c_str(), stats.successRate,
                stats.meanDuration, stats.meanReturn, stats.meanDecisions, stats.msPerDecision);
    if (cl.hasSwitch("json")) std::printf("%s\n", toJson(stats).c_str());
    return 0;
  });
}

}  // namespace relact::internal
