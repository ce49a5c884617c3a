#pragma once
// The fact of a change event. The state hands out its change events in batches that keep only
// the tuples' symbol ids; the Fact with the symbol texts is built when the event is first read.
// Draining a tick's events therefore costs a few dozen bytes per event, and reading one costs
// what copying it used to (a rule run can derive 10^5 facts in one tick, a consumer may look
// only at some). Reads are thread-safe: the built Fact is published with compare-and-swap.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "relational/Fact.h"
#include "relational/HugePageAllocator.h"
#include "relational/SymbolTable.h"

namespace relact::internal {

/// Tuples of one takeChanges() call, as symbol ids; the symbol table they refer to is kept alive.
struct ChangeBatch {
  explicit ChangeBatch(std::shared_ptr<const SymbolTable> symbolTable)
      : symbols(std::move(symbolTable)) {}
  /// Appends a tuple, returning its index.
  std::uint32_t add(const SymbolId* ids, std::uint32_t arity);

  std::shared_ptr<const SymbolTable> symbols;
  std::vector<SymbolId, HugePageAllocator<SymbolId>> ids;
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>>
      starts;  // tuple i is ids[starts[i] .. starts[i + 1])
};

class ChangedFact {
 public:
  ChangedFact() : ChangedFact(Fact{}) {}
  /// A fact already built (one with parameters or a value, or a snapshot).
  ChangedFact(Fact fact);  // NOLINT(google-explicit-constructor): StateChange{op, fact} works
  /// Tuple `index` of `batch`, without parameters or value.
  ChangedFact(std::shared_ptr<const ChangeBatch> batch, std::uint32_t index)
      : batch_(std::move(batch)), index_(index) {}
  ChangedFact(const ChangedFact& other);
  ChangedFact(ChangedFact&& other) noexcept;
  ChangedFact& operator=(ChangedFact other) noexcept;
  ~ChangedFact();

  /// The fact, built on the first call.
  const Fact& get() const;
  /// toString of the fact; for a tuple of a batch, formatted from its ids without building it.
  std::string text() const;
  /// The first symbol (the predicate), without building the fact; "" for an empty fact.
  const std::string& predicate() const;
  operator const Fact&() const { return get(); }  // NOLINT: reads like the Fact it was
  const Fact* operator->() const { return &get(); }

 private:
  std::shared_ptr<const ChangeBatch> batch_;  // null: fact_ holds the fact from the start
  std::uint32_t index_ = 0;
  mutable std::atomic<Fact*> fact_{nullptr};  // owned
};

}  // namespace relact::internal
