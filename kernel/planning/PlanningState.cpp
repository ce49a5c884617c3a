#include "planning/PlanningState.h"

#include <algorithm>

namespace relact::internal {

namespace {

auto lowerBound(std::vector<StateEntry>& entries, AtomId atom) {
  return std::lower_bound(entries.begin(), entries.end(), atom,
                          [](const StateEntry& e, AtomId a) { return e.atom < a; });
}

bool sameValue(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace

const StateEntry* PlanningState::find(AtomId atom) const {
  return const_cast<PlanningState*>(this)->find(atom);
}

StateEntry* PlanningState::find(AtomId atom) {
  auto it = lowerBound(entries, atom);
  return it != entries.end() && it->atom == atom ? &*it : nullptr;
}

bool PlanningState::set(AtomId atom, double value, std::uint32_t duration, bool setValue) {
  auto it = lowerBound(entries, atom);
  if (it != entries.end() && it->atom == atom) {
    if (!setValue || (sameValue(it->value, value) && it->duration == duration)) return false;
    it->value = value;
    it->duration = duration;
    return true;
  }
  entries.insert(it, StateEntry{atom, setValue ? duration : 0,
                                setValue ? value : std::nan("")});
  return true;
}

bool PlanningState::erase(AtomId atom) {
  auto it = lowerBound(entries, atom);
  if (it == entries.end() || it->atom != atom) return false;
  entries.erase(it);
  return true;
}

std::uint64_t PlanningState::hash() const {
  std::uint64_t hash = 0x84222325cbf29ce4ull;
  for (const StateEntry& e : entries) {
    std::uint64_t bits = 0;
    if (e.hasValue()) std::memcpy(&bits, &e.value, sizeof bits);
    hash = (hash ^ e.atom) * 0x100000001b3ull;
    hash = (hash ^ bits ^ (std::uint64_t{e.duration} << 48)) * 0xff51afd7ed558ccdull;
  }
  return hash ^ (hash >> 32);
}

bool operator==(const PlanningState& a, const PlanningState& b) {
  return a.entries.size() == b.entries.size() &&
         std::equal(a.entries.begin(), a.entries.end(), b.entries.begin(),
                    [](const StateEntry& x, const StateEntry& y) {
                      return x.atom == y.atom && x.duration == y.duration &&
                             sameValue(x.value, y.value);
                    });
}

}  // namespace relact::internal
