#pragma once
// The argument index of the fact store: (predicate, arity, position, symbol) -> the slots of the
// facts with that symbol at that position. Open addressing with linear probing in one array of
// keys and buckets, so a lookup is a multiply and (mostly) one cache line, not a division by a
// prime and a walk over heap nodes as in std::unordered_map; erasing shifts the entries after
// it back, so there are no tombstones. Bucket pointers stay valid until the next tryEmplace or
// erase. The home of a key is its hash scaled to the capacity (multiply and shift), so the
// capacity need not be a power of two: a table reserved for a fact file is 5/4 of its keys, not
// up to 5/2 (at 2 * 10^6 keys, 60 MB instead of 100 MB, every page of it touched).
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "relational/Prefetch.h"
#include "relational/SlotBucket.h"
#include "relational/SymbolTable.h"

namespace relact::internal {

struct BucketKey {
  SymbolId predicate;
  SymbolId symbol;
  std::uint32_t arityAndPosition;  // arity << 16 | position
  bool operator==(const BucketKey& o) const {
    return predicate == o.predicate && symbol == o.symbol &&
           arityAndPosition == o.arityAndPosition;
  }
};

class BucketIndex {
 public:
  SlotBucket* find(const BucketKey& key) {
    std::size_t i = indexOf(key);
    return i == kMissing ? nullptr : &entries_[i].bucket;
  }
  const SlotBucket* find(const BucketKey& key) const {
    std::size_t i = indexOf(key);
    return i == kMissing ? nullptr : &entries_[i].bucket;
  }
  /// The bucket of `key`, and whether it is new (then empty).
  std::pair<SlotBucket*, bool> tryEmplace(const BucketKey& key) {
    if ((size_ + 1) * 5 > entries_.size() * 4) grow();  // at most 4/5 full
    std::size_t i = homeOf(key);
    for (; entries_[i].used(); i = next(i))
      if (entries_[i].key == key) return {&entries_[i].bucket, false};
    entries_[i].key = key;
    ++size_;
    return {&entries_[i].bucket, true};
  }
  void erase(const BucketKey& key) {
    std::size_t i = indexOf(key);
    if (i == kMissing) return;
    entries_[i] = Entry{};
    // Backward shift: an entry after the hole moves into it unless its home lies after the hole.
    for (std::size_t j = next(i); entries_[j].used(); j = next(j)) {
      if (distance(homeOf(entries_[j].key), j) >= distance(i, j)) {
        entries_[i] = std::move(entries_[j]);
        entries_[j] = Entry{};
        i = j;
      }
    }
    --size_;
  }
  std::size_t size() const { return size_; }
  /// Starts loading the entry where a lookup of `key` begins (a hint; the table may still grow).
  void prefetch(const BucketKey& key) const {
    if (!entries_.empty()) prefetchLine(&entries_[homeOf(key)]);
  }
  /// Room for `entries` keys without growing: a bulk load then never holds the old and the new
  /// table at once (at 2 * 10^5 buckets that was a third of the peak).
  void reserve(std::size_t entries) {
    if (entries * 5 <= entries_.size() * 4) return;
    // Geometric still, so that many small reserves do not rehash for each.
    rehash(std::max({kMinCapacity, entries + entries / 4 + 1, 2 * entries_.size()}));
  }
  std::size_t capacity() const { return entries_.size(); }

 private:
  static constexpr std::size_t kMissing = ~std::size_t{0};
  static constexpr std::size_t kMinCapacity = 16;
  struct Entry {
    BucketKey key{kNoSymbol, 0, 0};
    SlotBucket bucket;
    bool used() const { return key.predicate != kNoSymbol; }
  };
  // Two entries per fact of a file whose symbols are mostly new (each symbol's own bucket).
  static_assert(sizeof(Entry) == 24, "an index entry is a key and an inline bucket");

  static std::uint64_t hashOf(const BucketKey& k) {
    std::uint64_t h = (std::uint64_t{k.predicate} << 32 | k.symbol) ^
                      std::uint64_t{k.arityAndPosition} * 0x9e3779b97f4a7c15ull;
    h ^= h >> 33;  // murmur3's finaliser
    h *= 0xff51afd7ed558ccdull;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ull;
    return h ^ (h >> 33);
  }
  /// The hash's high half scaled to [0, capacity): any capacity, no division.
  std::size_t homeOf(const BucketKey& key) const {
    return static_cast<std::size_t>((hashOf(key) >> 32) * entries_.size() >> 32);
  }
  std::size_t next(std::size_t i) const { return i + 1 == entries_.size() ? 0 : i + 1; }
  /// Steps of linear probing from `from` to `to`, across the wrap.
  std::size_t distance(std::size_t from, std::size_t to) const {
    return to >= from ? to - from : to + entries_.size() - from;
  }
  std::size_t indexOf(const BucketKey& key) const {
    if (entries_.empty()) return kMissing;
    for (std::size_t i = homeOf(key); entries_[i].used(); i = next(i))
      if (entries_[i].key == key) return i;
    return kMissing;
  }
  // A table grown from empty doubles, through powers of two. One reserved for a fact file (5/4
  // of its keys, any size) grows by half: rules that then add a few keys more do not double it
  // (join3 at 10^6: 30 MB more than without the reserve; rounding up to a power of two, 50 MB
  // for negjoin). Growing every table by half cost a scenario of 10^5 facts 10 MB of peak in
  // intermediate tables.
  void grow() {
    std::size_t capacity = entries_.size();
    if (capacity == 0) capacity = kMinCapacity;
    else if ((capacity & (capacity - 1)) == 0) capacity *= 2;
    else capacity += capacity / 2;
    rehash(capacity);
  }
  void rehash(std::size_t capacity) {
    Entries old = std::move(entries_);
    entries_ = Entries(capacity);
    for (Entry& entry : old) {
      if (!entry.used()) continue;
      std::size_t i = homeOf(entry.key);
      while (entries_[i].used()) i = next(i);
      entries_[i] = std::move(entry);
    }
  }

  using Entries = std::vector<Entry, HugePageAllocator<Entry>>;
  Entries entries_;
  std::size_t size_ = 0;
};

}  // namespace relact::internal
