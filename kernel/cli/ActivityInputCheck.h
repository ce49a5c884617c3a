#pragma once
// `relact check` beyond the scenario: the files the bundled activities will read, named by the
// facts a run can add (the scenario's facts, rule effects, facts in rule files, scripted adds).
#include <string>
#include <vector>

#include "core/Scenario.h"
#include "relact/World.h"

namespace relact::internal {

/// Reads every KOMO specs file named by a `(KOMO){ specs="..." }` fact (relative to the
/// scenario's folder) and every trajectory named by a `(runTrajectory){ file="..." }` fact
/// (default trajectory.dat, relative to `outputDir`) that exists already -- a missing
/// trajectory is normal before KOMO has written it. Returns one line per problem, each starting
/// with the file, line and column of the bad input.
std::vector<std::string> checkActivityInputs(const Scenario& scenario, const std::string& outputDir,
                                             relact::World* world);

}  // namespace relact::internal
