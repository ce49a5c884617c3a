#pragma once
// Interned ground atoms: a tuple of symbol ids gets a dense 32-bit id, so that a planning state
// is a short sorted vector of integers that hashes and compares cheaply.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "relational/SymbolTable.h"

namespace relact::internal {

using AtomId = std::uint32_t;
inline constexpr AtomId kNoAtom = 0xffffffffu;

class AtomTable {
 public:
  AtomId intern(const SymbolId* ids, std::uint32_t arity);
  AtomId find(const SymbolId* ids, std::uint32_t arity) const;
  const SymbolId* ids(AtomId atom) const { return data_.data() + offsets_[atom]; }
  std::uint32_t arity(AtomId atom) const { return offsets_[atom + 1] - offsets_[atom]; }
  std::size_t size() const { return offsets_.size() - 1; }

 private:
  static std::uint64_t hashOf(const SymbolId* ids, std::uint32_t arity);
  bool equal(AtomId atom, const SymbolId* ids, std::uint32_t arity) const;

  std::vector<SymbolId> data_;
  std::vector<std::uint32_t> offsets_{0};
  std::unordered_multimap<std::uint64_t, AtomId> index_;
};

}  // namespace relact::internal
