#include "relational/SymbolTable.h"

#include <functional>
#include <stdexcept>

namespace relact::internal {

std::uint64_t SymbolTable::hashOf(std::string_view text) {
  return std::hash<std::string_view>{}(text);
}

std::size_t SymbolTable::probe(std::string_view text, std::uint64_t hash) const {
  std::size_t mask = cells_.size() - 1;
  auto tag = static_cast<std::uint32_t>(hash >> 32);
  for (std::size_t i = hash & mask;; i = (i + 1) & mask) {
    const Cell& cell = cells_[i];
    if (cell.id == kNoSymbol || (cell.tag == tag && names_[cell.id] == text)) return i;
  }
}

void SymbolTable::grow() {
  std::vector<Cell> old(cells_.empty() ? 64 : 2 * cells_.size());
  cells_.swap(old);
  for (const Cell& cell : old)
    if (cell.id != kNoSymbol) {
      std::uint64_t hash = hashOf(names_[cell.id]);
      cells_[probe(names_[cell.id], hash)] = {cell.id, static_cast<std::uint32_t>(hash >> 32)};
    }
}

SymbolId SymbolTable::intern(std::string_view text) {
  if (5 * (names_.size() + 1) > 4 * cells_.size()) grow();
  std::uint64_t hash = hashOf(text);
  Cell& cell = cells_[probe(text, hash)];
  if (cell.id != kNoSymbol) return cell.id;
  if (names_.size() >= kNoSymbol) throw std::length_error("SymbolTable::intern: too many symbols");
  auto id = static_cast<SymbolId>(names_.size());
  names_.emplace_back() = std::string(text);
  cell = {id, static_cast<std::uint32_t>(hash >> 32)};
  return id;
}

SymbolId SymbolTable::find(std::string_view text) const {
  if (cells_.empty()) return kNoSymbol;
  const Cell& cell = cells_[probe(text, hashOf(text))];
  return cell.id;
}

}  // namespace relact::internal
