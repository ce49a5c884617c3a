#include "planning/MctsSolver.h"

#include <cmath>
#include <limits>

namespace relact::internal {

MctsSolver::MctsSolver(RapSimulator& simulator, const SolverOptions& options)
    : simulator_(simulator), options_(options), random_(options.seed) {}

std::uint32_t MctsSolver::addNode(PlanningState state, std::vector<Decision> decisions) {
  Node node;
  node.state = std::move(state);
  node.edges.resize(decisions.size());
  node.decisions = std::move(decisions);
  nodes_.push_back(std::move(node));
  return static_cast<std::uint32_t>(nodes_.size() - 1);
}

std::size_t MctsSolver::select(const Node& node) {
  // Untried decisions first, in random order; then UCB1 with the exploration scaled to the
  // spread of the returns seen, so one constant suits domains of any reward scale.
  std::uint32_t untried = 0;
  for (const Edge& e : node.edges) untried += e.visits == 0;
  if (untried > 0) {
    std::uint32_t pick = random_.below(untried);
    for (std::size_t i = 0; i < node.edges.size(); ++i)
      if (node.edges[i].visits == 0 && pick-- == 0) return i;
  }
  double spread = std::max(highest_ - lowest_, 1e-6);
  double logN = std::log(static_cast<double>(node.visits));
  std::size_t best = 0;
  double bestScore = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < node.edges.size(); ++i) {
    const Edge& e = node.edges[i];
    double score = e.total / e.visits + options_.exploration * spread * std::sqrt(logN / e.visits);
    if (score > bestScore) {
      bestScore = score;
      best = i;
    }
  }
  return best;
}

double MctsSolver::simulate(std::uint32_t nodeIndex, PlanningState state, int depth) {
  std::size_t a = select(nodes_[nodeIndex]);
  Decision decision = nodes_[nodeIndex].decisions[a];
  RandomChance chance(random_);
  std::vector<Decision> next;
  StepResult r = simulator_.step(state, decision, chance, depth, next);
  double value = r.reward;
  if (!r.terminal) {
    double discount = std::pow(simulator_.domain().parameters.gamma, r.duration);
    std::uint64_t hash = state.hash();
    std::uint32_t child = 0xffffffffu;
    for (const Outcome& o : nodes_[nodeIndex].edges[a].outcomes)
      if (o.hash == hash && nodes_[o.node].state == state) child = o.node;
    if (child != 0xffffffffu) {
      value += discount * simulate(child, std::move(state), depth + 1);
    } else {
      std::uint32_t created = addNode(state, next);
      nodes_[nodeIndex].edges[a].outcomes.push_back({hash, created});
      value += discount * randomRollout(simulator_, std::move(state), depth + 1, std::move(next),
                                        random_);
    }
  }
  Node& node = nodes_[nodeIndex];  // nodes_ may have grown
  node.visits++;
  node.edges[a].visits++;
  node.edges[a].total += value;
  return value;
}

std::size_t MctsSolver::choose(const PlanningState& state, int decisionsTaken,
                               const std::vector<Decision>& decisions) {
  nodes_.clear();
  anyReturn_ = false;
  lowest_ = highest_ = 0;
  addNode(state, decisions);
  SolverBudget budget(options_);
  for (int i = 0; budget.more(i); ++i) {
    double g = simulate(0, state, decisionsTaken);
    if (!anyReturn_ || g < lowest_) lowest_ = g;
    if (!anyReturn_ || g > highest_) highest_ = g;
    anyReturn_ = true;
  }
  const Node& root = nodes_[0];
  rootValues_.assign(root.edges.size(), 0);
  std::size_t best = 0;
  for (std::size_t i = 0; i < root.edges.size(); ++i) {
    const Edge& e = root.edges[i];
    rootValues_[i] = e.visits ? e.total / e.visits : -std::numeric_limits<double>::infinity();
    const Edge& b = root.edges[best];
    if (e.visits > b.visits || (e.visits == b.visits && rootValues_[i] > rootValues_[best]))
      best = i;
  }
  return best;
}

}  // namespace relact::internal
