#pragma once
// A state of the RAP simulator: the ground atoms that hold, sorted by atom id, each with its
// value (a go-fact's time-to-go; NaN for a plain fact) and its duration model.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "planning/AtomTable.h"

namespace relact::internal {

struct StateEntry {
  AtomId atom;
  std::uint32_t duration;  // index into Domain::durations
  double value;            // NaN: no value

  bool hasValue() const { return !std::isnan(value); }
};

struct PlanningState {
  std::vector<StateEntry> entries;

  const StateEntry* find(AtomId atom) const;
  StateEntry* find(AtomId atom);
  /// Adds the atom or sets its value; true if something changed.
  bool set(AtomId atom, double value, std::uint32_t duration, bool setValue);
  bool erase(AtomId atom);
  std::uint64_t hash() const;
};

bool operator==(const PlanningState& a, const PlanningState& b);

struct PlanningStateHash {
  std::size_t operator()(const PlanningState& s) const { return s.hash(); }
};

/// Values are kept on a 1e-9 grid, so that the same times reached by different sums compare equal.
inline double snapTime(double t) {
  return std::round(t * 1e9) / 1e9;
}

}  // namespace relact::internal
