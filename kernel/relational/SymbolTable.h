#pragma once
// Interned symbols: each distinct symbol text gets a dense 32-bit id, so that the fact store and
// the rule matcher compare and hash integers instead of strings.
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>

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
  StableArray<std::string> names_;  // the strings (and the views into them) stay in place
  std::unordered_map<std::string_view, SymbolId> ids_;
};

}  // namespace relact::internal
