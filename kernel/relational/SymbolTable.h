#pragma once
// Interned symbols: each distinct symbol text gets a dense 32-bit id, so that the fact store and
// the rule matcher compare and hash integers instead of strings.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "relational/StableArray.h"

namespace relact::internal {

using SymbolId = std::uint32_t;
inline constexpr SymbolId kNoSymbol = 0xffffffffu;

class SymbolTable {
 public:
  /// The id of `text`, adding it if new.
  SymbolId intern(std::string_view text);
  /// The id of `text`, or kNoSymbol if it was never interned. Safe for concurrent readers.
  SymbolId find(std::string_view text) const;
  /// Safe while another thread interns new symbols, for an id the reader got before (through a
  /// lock or another happens-before edge): names never move and the chunk table never grows.
  const std::string& name(SymbolId id) const { return names_[id]; }
  std::size_t size() const { return names_.size(); }

 private:
  // Open addressing, linear probing, at most 4/5 full (the tag spares the string compares of
  // the longer probe runs): 8-byte cells instead of
  // a heap node per symbol (a fact file of 10^5 facts interns about as many symbols, and the
  // node map's allocations and pointer chasing were a quarter of loading it).
  struct Cell {
    SymbolId id = kNoSymbol;  // kNoSymbol: empty
    std::uint32_t tag = 0;    // the hash's high half: most mismatches skip the string compare
  };
  static std::uint64_t hashOf(std::string_view text);
  /// The cell holding `text`, or the empty cell where it would go. cells_ must not be empty.
  std::size_t probe(std::string_view text, std::uint64_t hash) const;
  void grow();

  StableArray<std::string> names_;  // the strings stay in place
  std::vector<Cell> cells_;         // size a power of two
};

}  // namespace relact::internal
