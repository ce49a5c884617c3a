#pragma once
// An open-addressing hash set of fact slots keyed by their symbol-id tuple. It stores the 32-bit
// slot numbers with 32 bits of their hash; the tuples live in the store's slots, which `TupleOf`
// (a callable from slot to IdSpan) gives. That keeps the "is this tuple present" index at a few
// bytes per fact.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "relational/HugePageAllocator.h"
#include "relational/Prefetch.h"
#include "relational/SymbolTable.h"

namespace relact::internal {

/// A view of a tuple of symbol ids.
struct IdSpan {
  const SymbolId* data = nullptr;
  std::uint32_t size = 0;
  const SymbolId* begin() const { return data; }
  const SymbolId* end() const { return data + size; }
  bool operator==(const IdSpan& other) const {
    if (size != other.size) return false;
    for (std::uint32_t i = 0; i < size; ++i)
      if (data[i] != other.data[i]) return false;
    return true;
  }
};

inline std::uint64_t hashTuple(IdSpan tuple) {
  std::uint64_t hash = 0x9e3779b97f4a7c15ull ^ tuple.size;
  for (SymbolId id : tuple) hash = (hash ^ id) * 0xff51afd7ed558ccdull + 0x9e3779b97f4a7c15ull;
  hash ^= hash >> 33;  // murmur3's finaliser: the low bits (the table index) see all input bits
  hash *= 0xc4ceb9fe1a85ec53ull;
  return hash ^ (hash >> 33);
}

template <class TupleOf>
class TupleTable {
 public:
  static constexpr std::uint32_t kMissing = 0xffffffffu;

  explicit TupleTable(TupleOf tupleOf) : tupleOf_(std::move(tupleOf)) {}

  /// The slot holding `tuple`, or kMissing.
  std::uint32_t find(IdSpan tuple) const {
    if (cells_.empty()) return kMissing;
    std::uint32_t tag = tagOf(hashTuple(tuple));
    std::size_t mask = cells_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      const Cell& cell = cells_[i];
      if (cell.slot == kEmpty) return kMissing;
      if (cell.tag == tag && cell.slot != kErased && tupleOf_(cell.slot) == tuple) return cell.slot;
    }
  }
  /// Starts loading the cell where a lookup of `tuple` begins (a hint; the table may still grow).
  void prefetch(IdSpan tuple) const {
    if (cells_.empty()) return;
    prefetchLine(&cells_[tagOf(hashTuple(tuple)) & (cells_.size() - 1)]);
  }
  /// Adds `slot`, whose tuple must not be present yet.
  void insert(std::uint32_t slot) {
    if ((used_ + 1) * 2 > cells_.size()) grow();
    place(slot, tagOf(hashTuple(tupleOf_(slot))));
    ++size_;
  }
  /// Removes the entry of `tuple`, if present.
  void erase(IdSpan tuple) {
    if (cells_.empty()) return;
    std::uint32_t tag = tagOf(hashTuple(tuple));
    std::size_t mask = cells_.size() - 1;
    for (std::size_t i = tag & mask;; i = (i + 1) & mask) {
      Cell& cell = cells_[i];
      if (cell.slot == kEmpty) return;
      if (cell.tag == tag && cell.slot != kErased && tupleOf_(cell.slot) == tuple) {
        // An erased cell followed by an empty one ends no probe sequence: make it empty.
        cell.slot = cells_[(i + 1) & mask].slot == kEmpty ? kEmpty : kErased;
        if (cell.slot == kEmpty) --used_;
        --size_;
        return;
      }
    }
  }
  std::size_t size() const { return size_; }
  /// Room for `more` tuples without growing: a bulk load rehashes once, into a table half as
  /// large as growing step by step would end at.
  void reserve(std::size_t more) {
    if ((used_ + more) * 2 <= cells_.size()) return;
    std::size_t capacity = 16;
    while (capacity < (size_ + more) * 2) capacity *= 2;
    rehash(capacity);
  }
  std::size_t capacity() const { return cells_.size(); }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffffu;
  static constexpr std::uint32_t kErased = 0xfffffffeu;
  // The tag (32 hash bits, which also give the home cell) filters mismatching cells without
  // reading their tuple, and lets a rehash place cells without reading tuples either.
  struct Cell {
    std::uint32_t slot;
    std::uint32_t tag;
  };
  static std::uint32_t tagOf(std::uint64_t hash) { return static_cast<std::uint32_t>(hash); }

  void place(std::uint32_t slot, std::uint32_t tag) {
    std::size_t mask = cells_.size() - 1;
    std::size_t i = tag & mask;
    while (cells_[i].slot != kEmpty && cells_[i].slot != kErased) i = (i + 1) & mask;
    if (cells_[i].slot == kEmpty) ++used_;
    cells_[i] = {slot, tag};
  }
  void grow() {
    // Rehash into a table at least four times the live size; erased cells are dropped.
    std::size_t capacity = 16;
    while (capacity < (size_ + 1) * 4) capacity *= 2;
    rehash(capacity);
  }
  void rehash(std::size_t capacity) {
    std::vector<Cell, HugePageAllocator<Cell>> old = std::move(cells_);
    cells_.assign(capacity, Cell{kEmpty, 0});
    used_ = 0;
    for (const Cell& cell : old)
      if (cell.slot != kEmpty && cell.slot != kErased) place(cell.slot, cell.tag);
  }

  TupleOf tupleOf_;
  std::vector<Cell, HugePageAllocator<Cell>> cells_;
  std::size_t size_ = 0;
  std::size_t used_ = 0;  // live plus erased cells
};

}  // namespace relact::internal
