#pragma once
// `relact plan DOMAIN.g [--solver mcts|mc|exact] [--episodes N] [--seed S]
//  [--budget-ms B | --rollouts R] [--trace] [--json]`: simulates episodes of a RAP domain with
// a solver choosing every decision (docs/planning.md).
#include "cli/CommandLine.h"

namespace relact::internal {

int planCommand(const CommandLine& cl);

}  // namespace relact::internal
