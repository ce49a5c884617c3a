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
    // The hash's high half. It also gives the cell's home (its top bits), so growing places
    // the cells without reading a name: at 10^6 symbols each name read was a cache miss.
    std::uint32_t tag = 0;
  };
  static std::uint32_t tagOf(std::uint64_t hash) { return static_cast<std::uint32_t>(hash >> 32); }
  std::size_t homeOf(std::uint32_t tag) const {
    return static_cast<std::size_t>(std::uint64_t{tag} * cells_.size() >> 32);
  }
  static std::uint64_t hashOf(std::string_view text);
  /// The cell holding `text`, or the empty cell where it would go. cells_ must not be empty.
  std::size_t probe(std::string_view text, std::uint32_t tag) const;
  void grow();

  StableArray<std::string> names_;                    // the strings stay in place
  std::vector<Cell> cells_;  // size a power of two
};

}  // namespace relact::internal
