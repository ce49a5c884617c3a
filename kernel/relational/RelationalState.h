#pragma once
// The relational state (docs/hot-reload.md): the set of facts, indexed by predicate and by argument
// position, with change events for the scheduler and a change journal for the rule engine.
//
// Storage: a fact is its slot, a few dozen bytes in a StableArray: the tuple's symbol ids (inline
// up to arity 3), its position in each index bucket and its sequence number. The Fact object
// with the symbol texts is built only when someone asks for it (find, query, factOf) or when the
// fact carries parameters or a value, so rules can derive hundreds of thousands of facts without
// a heap allocation per fact.
//
// Threads: not safe for concurrent writers; the kernel serialises changes. The const methods
// may run concurrently with each other while no writer runs: the only thing they write is the
// lazily built Fact of a slot, which is published with an atomic compare-and-swap.
#include <atomic>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "relational/BucketIndex.h"
#include "relational/ChangedFact.h"
#include "relational/Fact.h"
#include "relational/FactPattern.h"
#include "relational/HugePageAllocator.h"
#include "relational/StableArray.h"
#include "relational/SymbolTable.h"
#include "relational/TupleTable.h"

namespace relact::internal {

enum class ChangeOp { Add, Remove };

/// One change of the state, as the scheduler consumes them (an Add also reports a change of the
/// parameters or the value of a fact already present).
struct StateChange {
  ChangeOp op;
  /// Converts to const Fact& (built when first read).
  ChangedFact fact;
};

/// What the rule engine needs to know of a change: Add names the slot that holds the new fact
/// (valid while the slot still carries `seq`); Remove keeps the removed tuple's ids.
struct JournalEntry {
  ChangeOp op;
  std::uint32_t slot;  // Add: the fact's slot; Remove: offset of the ids in Journal::ids
  std::uint32_t arity;
  std::uint64_t seq;  // Add: the fact's sequence number
};

struct Journal {
  std::vector<JournalEntry> entries;
  std::vector<SymbolId> ids;
  bool empty() const { return entries.empty(); }
  void clear() {
    entries.clear();
    ids.clear();
  }
};

class RelationalState {
 public:
  using SlotId = std::uint32_t;
  using Bucket = SlotBucket;
  static constexpr SlotId kNoSlot = 0xffffffffu;

  RelationalState();
  RelationalState(const RelationalState&) = delete;
  RelationalState& operator=(const RelationalState&) = delete;
  ~RelationalState();

  /// Adds a fact (its '!' is ignored). A new tuple, or a present tuple with other parameters or
  /// another value, gives true and a change event; an identical fact gives false.
  /// std::invalid_argument if a symbol is not a valid symbol (docs/facts-and-rules.md).
  bool add(const Fact& fact);
  /// Removes the fact with this tuple; true if it was there.
  bool remove(const std::vector<std::string>& tuple);
  /// add(), or remove() when the fact is negated.
  bool apply(const Fact& fact);

  /// Hash lookup, no scan.
  bool contains(const std::vector<std::string>& tuple) const;
  /// The fact with this tuple or nullptr. Valid until that fact is removed.
  const Fact* find(const std::vector<std::string>& tuple) const;
  /// The facts that match `pattern` (docs/facts-and-rules.md, "Patterns"). Walks the smallest
  /// index bucket of a constant place, never the whole state.
  std::vector<const Fact*> query(const FactPattern& pattern) const;
  /// query() of a tuple pattern (`?X` variables, `_` any symbol).
  std::vector<const Fact*> query(const std::vector<std::string>& pattern) const;
  /// Whether some fact matches: a hash lookup when the pattern has no variable and no `_`.
  bool matches(const FactPattern& pattern) const;
  /// All facts, sorted by their text (for --final-state).
  std::vector<Fact> sortedFacts() const;
  std::size_t size() const { return tuples_.size(); }

  /// The changes since the last call, in the order they happened.
  std::vector<StateChange> takeChanges();
  std::size_t pendingChanges() const { return changes_.size(); }

  // ---- Id-level access, for the rule engine --------------------------------------------------
  const SymbolTable& symbols() const { return *symbols_; }
  SymbolId intern(std::string_view text) { return symbols_->intern(text); }
  SlotId findSlot(IdSpan tuple) const { return tuples_.find(tuple); }
  /// A hint that `tuple` will be looked up or added soon: the lookup's memory is loaded now.
  void prefetch(IdSpan tuple) const { tuples_.prefetch(tuple); }
  /// prefetch(), and the index entries an add or remove of `tuple` updates.
  void prefetchChange(IdSpan tuple) const {
    tuples_.prefetch(tuple);
    for (std::uint32_t position = 0; position < tuple.size; ++position)
      buckets_.prefetch(keyOf(tuple, position));
  }
  IdSpan tupleOf(SlotId slot) const { return {slots_[slot].data(), slots_[slot].arity}; }
  std::uint64_t seqOf(SlotId slot) const { return slots_[slot].seq; }
  /// The fact in `slot`, built on first request. Valid until that fact is removed.
  const Fact& factOf(SlotId slot) const;
  /// The facts of `predicate`/`arity` with `symbol` at `position` (position 0: all facts of the
  /// predicate, pass symbol == predicate). nullptr when there are none.
  const Bucket* bucket(SymbolId predicate, std::uint32_t arity, std::uint32_t position,
                       SymbolId symbol) const;
  /// Calls visit(slot) for each fact of this arity that has ids[i] at every position i where
  /// ids[i] != kNoSymbol, walking the smallest index bucket (a hash lookup when all are bound).
  /// Stops early when visit returns false. Other constraints are the caller's to check.
  template <class Visit>
  void forEachCandidate(const SymbolId* ids, std::uint32_t arity, Visit&& visit) const;
  /// The predicates that have (or had) facts of this arity.
  const std::vector<SymbolId>* predicatesWithArity(std::uint32_t arity) const;
  /// add() and remove() on interned tuples.
  bool addTuple(IdSpan tuple, relact::Params params, std::optional<double> value);
  bool removeTuple(IdSpan tuple);
  /// A hint before adding many facts: about `buckets` new index buckets will be made (a new
  /// symbol makes one), so the index is sized once instead of growing step by step.
  void reserveBuckets(std::size_t buckets) { buckets_.reserve(buckets_.size() + buckets); }
  /// A hint before adding about `facts` new facts: the tuple table and the change events are
  /// sized once (each doubling would touch fresh memory, copy and free the old block).
  void reserveFacts(std::size_t facts);
  /// Live slots in the order their facts were added.
  std::vector<SlotId> slotsInOrder() const;
  /// The journal records structural changes (tuples added or removed) while enabled.
  void setJournaling(bool enabled);
  bool journaling() const { return journaling_; }
  void takeJournal(Journal& into);
  /// Distinguishes state objects, for a rule engine that remembers which state it ran on.
  std::uint64_t identity() const { return identity_; }
  /// An order-independent hash of the set of tuples (parameters and values not included): equal
  /// sets have equal hashes, whatever the history. Kept up to date with each add and remove, so
  /// the rule engine can see a state recur at the cost of one tuple hash per change.
  std::uint64_t tupleSetHash() const { return tupleSetHash_; }

 private:
  static constexpr std::uint32_t kInlineArity = 3;
  struct Slot {
    /// arity ids, then arity positions in their buckets: inline up to kInlineArity, else a heap
    /// block whose pointer the inline words hold (48 bytes a slot, not 56 with a pointer).
    SymbolId* data() { return arity <= kInlineArity ? inlineData : heapData(); }
    const SymbolId* data() const {
      return arity <= kInlineArity ? inlineData : heapData();
    }
    SymbolId* heapData() const {
      SymbolId* block;
      std::memcpy(&block, inlineData, sizeof block);
      return block;
    }
    std::uint64_t seq = 0;  // 0: a free slot
    std::uint32_t arity = 0;
    std::uint32_t pendingAdd = 0xffffffffu;  // its change event still to copy the fact from here
    // Owned; null until asked for, unless the fact has parameters or a value (then it holds
    // them). Atomic because concurrent readers may build it.
    mutable std::atomic<Fact*> fact{nullptr};
    SymbolId inlineData[2 * kInlineArity];  // data for arity <= kInlineArity
  };
  static_assert(sizeof(Slot) == 48, "a slot is 48 bytes: a file of 10^6 facts has 10^6 of them");
  static constexpr std::uint32_t kNone = 0xffffffffu;
  // A change event, materialised lazily: an Add copies the tuple from its slot in takeChanges(),
  // unless the fact changes first (then a snapshot is taken); a Remove keeps the removed tuple's
  // ids (or a snapshot, if the fact had parameters or a value). That keeps recording cheap while
  // rules derive many facts in one go.
  struct PendingChange {
    ChangeOp op;
    std::uint32_t slot;      // Add: the fact's slot; Remove: offset of its ids in removedIds_
    std::uint32_t arity;     // Remove: of the removed tuple
    std::uint32_t snapshot;  // index in snapshots_ (the fact as it was then), or kNone
  };
  static BucketKey keyOf(IdSpan tuple, std::uint32_t position) {
    return {tuple.data[0], tuple.data[position], tuple.size << 16 | position};
  }
  /// Converts a tuple of texts to ids without interning; false if a symbol is unknown.
  bool lookupIds(const std::vector<std::string>& tuple, std::vector<SymbolId>& ids) const;
  bool insert(IdSpan tuple, relact::Params&& params, std::optional<double> value);
  SlotId allocateSlot(IdSpan tuple);
  void releaseSlot(SlotId slot);
  /// A new Fact of the slot's tuple, with its parameters and value.
  Fact buildFact(SlotId slot) const;
  /// Whether the slot's fact has parameters or a value.
  bool hasExtras(SlotId slot) const;
  void link(SlotId slot);
  void unlink(SlotId slot);
  void recordAdd(SlotId slot);
  /// Takes the snapshot for a pending Add event of `slot` before its fact changes.
  void snapshotPending(SlotId slot);

  struct SlotTuple {
    const StableArray<Slot>* slots;
    IdSpan operator()(SlotId slot) const {
      const Slot& s = (*slots)[slot];
      return {s.data(), s.arity};
    }
  };

  std::shared_ptr<SymbolTable> symbols_;  // shared with the change batches handed out
  StableArray<Slot> slots_;
  std::vector<SlotId> freeSlots_;
  TupleTable<SlotTuple> tuples_;
  BucketIndex buckets_;
  std::unordered_map<std::uint32_t, std::vector<SymbolId>> predicatesByArity_;
  std::vector<PendingChange, HugePageAllocator<PendingChange>> changes_;
  std::vector<Fact> snapshots_;
  std::vector<SymbolId> removedIds_;
  std::size_t pendingIds_ = 0;  // symbol ids the pending changes will copy, to reserve for
  bool journaling_ = false;
  Journal journal_;
  std::uint64_t nextSeq_ = 1;
  std::uint64_t tupleSetHash_ = 0;  // sum of the tuples' set-hash terms (RelationalState.cpp)
  std::uint64_t identity_;
};

template <class Visit>
void RelationalState::forEachCandidate(const SymbolId* ids, std::uint32_t arity,
                                       Visit&& visit) const {
  bool allBound = true;
  for (std::uint32_t i = 0; i < arity; ++i) allBound = allBound && ids[i] != kNoSymbol;
  if (allBound) {
    if (SlotId slot = findSlot({ids, arity}); slot != kNoSlot) visit(slot);
    return;
  }
  auto walkPredicate = [&](SymbolId predicate) {
    // A bound argument's bucket is never larger than the predicate's, so that one is the
    // fallback only.
    const Bucket* smallest = nullptr;
    bool anyBound = false;
    for (std::uint32_t i = 1; i < arity; ++i) {
      if (ids[i] == kNoSymbol) continue;
      const Bucket* b = bucket(predicate, arity, i, ids[i]);
      if (!b) return true;
      if (!anyBound || b->size() < smallest->size()) smallest = b;
      anyBound = true;
    }
    if (!anyBound) smallest = bucket(predicate, arity, 0, predicate);
    if (!smallest) return true;
    for (SlotId slot : *smallest) {
      const SymbolId* tuple = slots_[slot].data();
      bool match = true;
      for (std::uint32_t i = 1; i < arity && match; ++i)
        match = ids[i] == kNoSymbol || ids[i] == tuple[i];
      if (match && !visit(slot)) return false;
    }
    return true;
  };
  if (ids[0] != kNoSymbol) {
    walkPredicate(ids[0]);
    return;
  }
  if (const auto* predicates = predicatesWithArity(arity))
    for (SymbolId predicate : *predicates)
      if (!walkPredicate(predicate)) return;
}

}  // namespace relact::internal
