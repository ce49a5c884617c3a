#include "relational/SymbolTable.h"

#include <functional>
#include <stdexcept>

namespace relact::internal {

std::uint64_t SymbolTable::hashOf(std::string_view text) {
  return std::hash<std::string_view>{}(text);
}

std::size_t SymbolTable::probe(std::string_view text, std::uint32_t tag) const {
  std::size_t mask = cells_.size() - 1;
  for (std::size_t i = homeOf(tag);; i = (i + 1) & mask) {
    const Cell& cell = cells_[i];
    if (cell.id == kNoSymbol || (cell.tag == tag && names_[cell.id] == text)) return i;
  }
}

void SymbolTable::grow() {
  std::vector<Cell> old(cells_.empty() ? 64 : 2 * cells_.size());
  cells_.swap(old);
  std::size_t mask = cells_.size() - 1;
  for (const Cell& cell : old) {
    if (cell.id == kNoSymbol) continue;
    std::size_t i = homeOf(cell.tag);
    while (cells_[i].id != kNoSymbol) i = (i + 1) & mask;
    cells_[i] = cell;
  }
}

SymbolId SymbolTable::intern(std::string_view text) {
  if (5 * (names_.size() + 1) > 4 * cells_.size()) grow();
  std::uint32_t tag = tagOf(hashOf(text));
  Cell& cell = cells_[probe(text, tag)];
  if (cell.id != kNoSymbol) return cell.id;
  if (names_.size() >= kNoSymbol) throw std::length_error("SymbolTable::intern: too many symbols");
  auto id = static_cast<SymbolId>(names_.size());
  names_.emplace_back() = std::string(text);
  cell = {id, tag};
  return id;
}

SymbolId SymbolTable::find(std::string_view text) const {
  if (cells_.empty()) return kNoSymbol;
  const Cell& cell = cells_[probe(text, tagOf(hashOf(text)))];
  return cell.id;
}

}  // namespace relact::internal
