#include "relational/SymbolTable.h"

#include <stdexcept>

namespace relact::internal {

SymbolId SymbolTable::intern(std::string_view text) {
  if (auto it = ids_.find(text); it != ids_.end()) return it->second;
  if (names_.size() >= kNoSymbol) throw std::length_error("SymbolTable::intern: too many symbols");
  auto id = static_cast<SymbolId>(names_.size());
  names_.emplace_back() = std::string(text);
  ids_.emplace(names_.back(), id);
  return id;
}

SymbolId SymbolTable::find(std::string_view text) const {
  auto it = ids_.find(text);
  return it == ids_.end() ? kNoSymbol : it->second;
}

}  // namespace relact::internal
