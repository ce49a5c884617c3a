#pragma once
// The built-in Planner activity (docs/planning.md):
//   (Planner){ domain="tasks.g" solver=mcts rollouts=300 }
// closes the loop between a RAP domain and the robot. The domain's facts live in the relational
// state; at each decision point the planner picks a decision and applies its effects; a go-fact
// whose action the scenario maps (`planning.actions`) starts that activity, whose conv ends the
// action with the termination rule's first effect block and whose fileerr/moveerr/error/abort
// with its last. Outcome counts per stochastic rule (the domain's p as a Dirichlet prior) are
// planned with and shown as facts, as is each choice: (decision NAME args).
#include <relact/sdk.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "planning/Solver.h"

namespace relact::internal {

class PlannerActivity : public relact::ActivityS {
 public:
  void configure() override;
  void activitySpinnerStep(double dt) override;
  ~PlannerActivity() override;

 private:
  struct Running {  // a mapped go-fact and the activity it started
    std::string activity;  // the activity's fact, as set
    std::string tuple;     // its tuple without parentheses, for the state facts
  };
  void readParameters();
  void readActionMap();
  void decide();
  void terminate(AtomId go, int forcedOutcome);
  void startMappedActions();
  void updatePosterior(const std::vector<Observation>& observations);
  void mirror();
  std::string textOf(const StateEntry& entry) const;

  std::shared_ptr<Domain> domain_;
  std::unique_ptr<RapSimulator> simulator_;
  std::unique_ptr<Solver> solver_;
  SolverOptions options_;
  double priorWeight_ = 2;
  Random random_{1};
  PlanningState state_;
  std::map<std::string, std::string> actions_;  // go predicate -> activity template
  std::map<AtomId, Running> running_;
  std::map<AtomId, double> remaining_;  // simulated time-to-go of unmapped go-facts
  std::map<std::string, std::string> mirrored_;  // tuple -> full text set in the kernel
  std::vector<std::vector<double>> counts_;      // per world rule: Dirichlet counts
  std::string decisionFact_;
  bool waiting_ = false;
  bool done_ = false;
  int taken_ = 0;
};

/// The factory the kernel registers as the built-in type "Planner".
const ActivityFactory* plannerActivityFactory();

}  // namespace relact::internal
