#pragma once
// What can be said about a problem before the first iteration: set-ups that will end in contact
// or in "no feasible solution", each named with the link, the object and the distance.
#include <string>
#include <vector>

#include "komo/Problem.h"

namespace relact::komo {

/// Warnings (one line each) about a problem that can be planned but probably not as meant:
///   - a reach target inside a fixed object of `world` (the frame can only get there through
///     contact);
///   - a reach frame inside a collision body of its own link (what the frame reaches, that link
///     touches);
///   - the pairs left out of the collision constraint (Problem::unmovable), one per link and
///     object.
std::vector<std::string> problemWarnings(const Problem& problem,
                                         const std::vector<ObjectInfo>& world);

/// Why the start configuration cannot begin a plan, or "": a constrained collision body more
/// than `tolerance` inside an object at q0. Names the deepest pair's link, object and depth.
std::string startCollision(const Problem& problem, double tolerance);

}  // namespace relact::komo
