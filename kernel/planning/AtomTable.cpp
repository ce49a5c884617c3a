#include "planning/AtomTable.h"

#include <algorithm>

namespace relact::internal {

std::uint64_t AtomTable::hashOf(const SymbolId* ids, std::uint32_t arity) {
  std::uint64_t hash = 0x9e3779b97f4a7c15ull ^ arity;
  for (std::uint32_t i = 0; i < arity; ++i) hash = (hash ^ ids[i]) * 0xff51afd7ed558ccdull;
  return hash ^ (hash >> 29);
}

bool AtomTable::equal(AtomId atom, const SymbolId* ids, std::uint32_t arity) const {
  return this->arity(atom) == arity && std::equal(ids, ids + arity, this->ids(atom));
}

AtomId AtomTable::find(const SymbolId* ids, std::uint32_t arity) const {
  auto [begin, end] = index_.equal_range(hashOf(ids, arity));
  for (auto it = begin; it != end; ++it)
    if (equal(it->second, ids, arity)) return it->second;
  return kNoAtom;
}

AtomId AtomTable::intern(const SymbolId* ids, std::uint32_t arity) {
  std::uint64_t hash = hashOf(ids, arity);
  auto [begin, end] = index_.equal_range(hash);
  for (auto it = begin; it != end; ++it)
    if (equal(it->second, ids, arity)) return it->second;
  AtomId atom = static_cast<AtomId>(size());
  data_.insert(data_.end(), ids, ids + arity);
  offsets_.push_back(static_cast<std::uint32_t>(data_.size()));
  index_.emplace(hash, atom);
  return atom;
}

}  // namespace relact::internal
