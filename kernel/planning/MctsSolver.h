#pragma once
// UCT Monte Carlo tree search with chance nodes: each decision of a node leads to the outcome
// states sampled so far (a stochastic rule or duration gives several), each its own node. The
// original FOL_World tree had no chance nodes and so was right for deterministic worlds only.
#include <cstdint>
#include <vector>

#include "planning/Solver.h"

namespace relact::internal {

class MctsSolver : public Solver {
 public:
  MctsSolver(RapSimulator& simulator, const SolverOptions& options);
  std::size_t choose(const PlanningState& state, int decisionsTaken,
                     const std::vector<Decision>& decisions) override;
  void reseed(std::uint64_t seed) override { random_.reseed(seed); }

  /// The root's mean return per decision after the last choose() (for tests and traces).
  const std::vector<double>& rootValues() const { return rootValues_; }

 private:
  struct Outcome {
    std::uint64_t hash;
    std::uint32_t node;
  };
  struct Edge {  // a decision of a node: the chance node over its outcomes
    int visits = 0;
    double total = 0;
    std::vector<Outcome> outcomes;
  };
  struct Node {
    PlanningState state;
    std::vector<Decision> decisions;
    std::vector<Edge> edges;
    int visits = 0;
  };

  double simulate(std::uint32_t node, PlanningState state, int depth);
  std::size_t select(const Node& node);
  std::uint32_t addNode(PlanningState state, std::vector<Decision> decisions);

  RapSimulator& simulator_;
  SolverOptions options_;
  Random random_;
  std::vector<Node> nodes_;
  double lowest_ = 0, highest_ = 0;
  bool anyReturn_ = false;
  std::vector<double> rootValues_;
};

}  // namespace relact::internal
